#pragma once
// A Fast DDS domain participant of the stack, built from the XML profiles in deploy/dds.
//
// The participant profile follows the domain kind (domains.hpp):
// - "omni.robot" and "omni.field": shared memory for the data, UDPv4 on the loopback interface
//   only for discovery and for peers without shared memory; discovery by unicast to 127.0.0.1,
//   no multicast. Nothing of these domains leaves the host. (Fast DDS 2.9 would by default use
//   its built-in SHM + UDPv4 on every interface, with multicast discovery.)
// - "omni.robot.images": the same with a 16 MiB shared-memory segment, for the processes that
//   write camera/image. A participant writes into its own segment, and Fast DDS commits the
//   whole segment in /dev/shm, so only image writers get the large one. Measured with 0.9 MB
//   frames at 50 Hz to two readers: 250 of 250 frames arrived through a 16 MiB segment, about
//   190 of 250 through the 512 KiB default.
// - "omni.team": Fast DDS's built-in transports (UDPv4 on every interface, plus shared memory
//   between participants on the same host), multicast discovery: the team's WLAN.
//
// The profiles file is found by resolveProfilesFile(). Writers and readers (typed.hpp) share the
// participant's internals through a shared pointer, so the participant's entities are deleted in
// the right order whatever order the C++ objects die in: each writer and reader deletes its own
// DDS entity, and the last owner deletes the publisher, subscriber, topics and the participant.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "dds/domains.hpp"
#include "dds/topics.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Publisher;
class Subscriber;
class Topic;
class TypeSupport;
class DataWriter;
class DataReader;
class DataReaderListener;
}  // namespace eprosima::fastdds::dds

namespace omni::dds {

/// The environment variable that names the XML profiles file.
inline constexpr const char* kProfilesEnv = "OMNI_DDS_PROFILES";
/// The file's name, in deploy/dds of the source tree and in share/omniteam/dds of an install.
inline constexpr const char* kProfilesFileName = "omniteam_profiles.xml";

/// The XML profiles file to use: `explicit_path` when not empty; else $OMNI_DDS_PROFILES when
/// set; else <executable dir>/../share/omniteam/dds/omniteam_profiles.xml when it exists (an
/// installed stack); else the source tree's deploy/dds/omniteam_profiles.xml (a build tree).
/// Throws std::runtime_error naming the candidate when the chosen file does not exist.
std::filesystem::path resolveProfilesFile(const std::filesystem::path& explicit_path = {});

/// The participant profile for a domain kind: "omni.robot", "omni.team" or "omni.field"; with
/// `writes_large_samples` on a robot domain, "omni.robot.images".
std::string_view participantProfile(DomainKind kind, bool writes_large_samples = false);

/// The shared-memory segment a writer of a large-samples topic (TopicSpec::large_samples)
/// needs at least in its participant; creating such a writer elsewhere throws.
inline constexpr std::uint32_t kLargeSampleSegmentBytes = 8U * 1024U * 1024U;

/// How to build a participant; every field may stay empty, e.g. `{.name = "robot_server"}`
/// (the `{}` initializers keep -Wmissing-field-initializers quiet for designated initializers).
struct ParticipantOptions {
  std::filesystem::path profiles_file{};  ///< empty: resolveProfilesFile()
  std::string profile{};                  ///< empty: participantProfile(domain.kind)
  std::string name{};                     ///< name shown by discovery tools, e.g. the process name
};

namespace detail {

/// The DDS entities behind a Participant, shared with its writers and readers (typed.hpp).
class ParticipantCore {
 public:
  ParticipantCore(const Domain& domain, const ParticipantOptions& options);
  ~ParticipantCore();
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  /// A data writer for `id`, with the QoS of the topic's XML profile; `type` is the topic's
  /// TypeSupport. Throws std::invalid_argument if the domain does not carry the topic, the type
  /// is not the table's, or the topic has large samples and this participant's shared-memory
  /// segment is smaller than kLargeSampleSegmentBytes; std::runtime_error if the profile
  /// disagrees with the table or Fast DDS refuses.
  eprosima::fastdds::dds::DataWriter* createWriter(TopicId id,
                                                   const eprosima::fastdds::dds::TypeSupport& type);
  /// The reader counterpart. `listener` (may be null) gets the statuses of `listen_mask`, a
  /// StatusMask value (data available, requested deadline missed). The reader is created
  /// disabled: nothing arrives and no listener fires until enableReader().
  eprosima::fastdds::dds::DataReader* createReader(
      TopicId id, const eprosima::fastdds::dds::TypeSupport& type,
      eprosima::fastdds::dds::DataReaderListener* listener, std::uint32_t listen_mask);
  /// Starts a reader from createReader(); on failure deletes it and throws std::runtime_error.
  void enableReader(eprosima::fastdds::dds::DataReader* reader);
  void deleteWriter(eprosima::fastdds::dds::DataWriter* writer) noexcept;
  void deleteReader(eprosima::fastdds::dds::DataReader* reader) noexcept;

  const Domain& domain() const { return domain_; }
  const std::filesystem::path& profilesFile() const { return profiles_file_; }
  eprosima::fastdds::dds::DomainParticipant& native() const { return *participant_; }

 private:
  eprosima::fastdds::dds::Topic* topicFor(const TopicSpec& spec,
                                          const eprosima::fastdds::dds::TypeSupport& type);
  void destroy() noexcept;

  Domain domain_;
  std::filesystem::path profiles_file_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;  // guards topics_ and type registration
  std::map<std::string, eprosima::fastdds::dds::Topic*, std::less<>> topics_;
  std::uint32_t shm_segment_bytes_ = 0;  // 0: no shared-memory transport
};

}  // namespace detail

/// A domain participant of the stack with one publisher and one subscriber; create it first
/// and hand it to the Writer and Reader templates of typed.hpp.
class Participant {
 public:
  /// Joins `domain` with the XML profile for its kind. Throws std::runtime_error when the
  /// profiles cannot be loaded or Fast DDS refuses the participant.
  explicit Participant(const Domain& domain, const ParticipantOptions& options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) noexcept = default;

  const Domain& domain() const { return core_->domain(); }
  const std::filesystem::path& profilesFile() const { return core_->profilesFile(); }
  eprosima::fastdds::dds::DomainParticipant& native() const { return core_->native(); }
  const std::shared_ptr<detail::ParticipantCore>& core() const { return core_; }

 private:
  std::shared_ptr<detail::ParticipantCore> core_;
};

}  // namespace omni::dds

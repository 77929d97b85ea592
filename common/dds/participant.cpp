#include "dds/participant.hpp"

#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <stdexcept>
#include <system_error>

#include "dds/qos.hpp"

#ifndef OMNI_DDS_SOURCE_PROFILES
#error "OMNI_DDS_SOURCE_PROFILES (the source tree's profiles file) must be defined by the build"
#endif

namespace omni::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

std::filesystem::path executableDirectory() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe.parent_path();
}

std::filesystem::path requireExisting(const std::filesystem::path& path, const char* source) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(std::string("DDS profiles file ") + path.string() + " (" + source +
                             ") does not exist");
  }
  return path;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) {
    out += "\n  " + line;
  }
  return out;
}

void loadProfiles(const std::filesystem::path& file) {
  // Fast DDS keeps the profiles of a file once loaded and answers OK to a second load of it.
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file.string()) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("Fast DDS could not load the DDS profiles file " + file.string());
  }
}

// The segment of the participant's shared-memory transport; Fast DDS's built-in one has
// 512 KiB. 0 when there is none.
std::uint32_t sharedMemorySegmentBytes(const fdds::DomainParticipantQos& qos) {
  constexpr std::uint32_t kBuiltinSegment = 512U * 1024U;
  std::uint32_t bytes = qos.transport().use_builtin_transports ? kBuiltinSegment : 0U;
  for (const auto& transport : qos.transport().user_transports) {
    if (const auto* shm =
            dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(
                transport.get())) {
      bytes = std::max(bytes, shm->segment_size());
    }
  }
  return bytes;
}

}  // namespace

std::filesystem::path resolveProfilesFile(const std::filesystem::path& explicit_path) {
  if (!explicit_path.empty()) {
    return requireExisting(explicit_path, "given explicitly");
  }
  if (const char* env = std::getenv(kProfilesEnv); env != nullptr && *env != '\0') {
    return requireExisting(env, kProfilesEnv);
  }
  if (const std::filesystem::path exe_dir = executableDirectory(); !exe_dir.empty()) {
    const std::filesystem::path installed =
        exe_dir.parent_path() / "share" / "omniteam" / "dds" / kProfilesFileName;
    std::error_code ec;
    if (std::filesystem::is_regular_file(installed, ec)) {
      return installed;
    }
  }
  return requireExisting(OMNI_DDS_SOURCE_PROFILES, "the source tree's default");
}

std::string_view participantProfile(DomainKind kind, bool writes_large_samples) {
  switch (kind) {
    case DomainKind::Robot:
      return writes_large_samples ? "omni.robot.images" : "omni.robot";
    case DomainKind::Team:
      return "omni.team";
    case DomainKind::Field:
      return "omni.field";
  }
  return "omni.robot";
}

namespace detail {

ParticipantCore::ParticipantCore(const Domain& domain, const ParticipantOptions& options)
    : domain_(domain), profiles_file_(resolveProfilesFile(options.profiles_file)) {
  if (domain.id < 0 || domain.id > kMaxDomainId) {
    throw std::invalid_argument("domain id must be in [0, " + std::to_string(kMaxDomainId) +
                                "], got " + std::to_string(domain.id));
  }
  loadProfiles(profiles_file_);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  const std::string profile =
      options.profile.empty() ? std::string(participantProfile(domain.kind)) : options.profile;
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("participant profile \"" + profile + "\" is missing in " +
                             profiles_file_.string());
  }
  if (!options.name.empty()) {
    qos.name(options.name);
  }
  shm_segment_bytes_ = sharedMemorySegmentBytes(qos);
  participant_ = factory->create_participant(domain.id, qos);
  if (participant_ == nullptr) {
    throw std::runtime_error("Fast DDS refused a participant on " + describe(domain) +
                             " with profile \"" + profile + "\"");
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  // Readers start disabled (enableReader): a listener must not fire before the typed Reader
  // holds its DataReader pointer, which a callback that calls take() uses.
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  subscriber_qos.entity_factory().autoenable_created_entities = false;
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    destroy();
    throw std::runtime_error("Fast DDS refused the publisher or subscriber on " + describe(domain));
  }
}

ParticipantCore::~ParticipantCore() { destroy(); }

void ParticipantCore::destroy() noexcept {
  if (participant_ == nullptr) {
    return;
  }
  // Children first (writers and readers, then publisher, subscriber and topics), then the
  // participant itself: Fast DDS refuses to delete a participant that still has entities.
  if (participant_->delete_contained_entities() != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "omni_dds: deleting the entities of %s failed\n",
                 describe(domain_).c_str());
  }
  if (fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_) !=
      ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "omni_dds: deleting the participant of %s failed\n",
                 describe(domain_).c_str());
  }
  participant_ = nullptr;
  publisher_ = nullptr;
  subscriber_ = nullptr;
  topics_.clear();
}

fdds::Topic* ParticipantCore::topicFor(const TopicSpec& spec, const fdds::TypeSupport& type) {
  if (!carriedOn(spec, domain_.kind)) {
    throw std::invalid_argument("topic " + std::string(spec.name) + " is not carried on the " +
                                std::string(toString(domain_.kind)) + " domain");
  }
  if (type.get_type_name() != spec.type_name) {
    throw std::invalid_argument("topic " + std::string(spec.name) + " carries " +
                                std::string(spec.type_name) + ", not " + type.get_type_name());
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = topics_.find(spec.name); it != topics_.end()) {
    return it->second;
  }
  if (participant_->find_type(type.get_type_name()).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("Fast DDS refused to register type " + type.get_type_name());
    }
  }
  fdds::Topic* topic = participant_->create_topic(std::string(spec.name), type.get_type_name(),
                                                  fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) {
    throw std::runtime_error("Fast DDS refused topic " + std::string(spec.name));
  }
  topics_.emplace(std::string(spec.name), topic);
  return topic;
}

fdds::DataWriter* ParticipantCore::createWriter(TopicId id, const fdds::TypeSupport& type) {
  const TopicSpec& spec = topicSpec(id);
  fdds::Topic* topic = topicFor(spec, type);
  if (spec.large_samples && shm_segment_bytes_ < kLargeSampleSegmentBytes) {
    throw std::invalid_argument("a writer of " + std::string(spec.name) +
                                " needs a participant with a shared-memory segment of at least " +
                                std::to_string(kLargeSampleSegmentBytes) + " bytes (profile \"" +
                                std::string(participantProfile(domain_.kind, true)) + "\")");
  }
  fdds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(std::string(spec.name), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("data_writer profile \"" + std::string(spec.name) +
                             "\" is missing in " + profiles_file_.string());
  }
  if (const auto mismatches = qosMismatches(spec, qos); !mismatches.empty()) {
    throw std::runtime_error("data_writer profile in " + profiles_file_.string() +
                             " disagrees with the topic table:" + joined(mismatches));
  }
  fdds::DataWriter* writer =
      publisher_->create_datawriter(topic, qos, nullptr, fdds::StatusMask::none());
  if (writer == nullptr) {
    throw std::runtime_error("Fast DDS refused a writer of " + std::string(spec.name) + " on " +
                             describe(domain_));
  }
  return writer;
}

fdds::DataReader* ParticipantCore::createReader(TopicId id, const fdds::TypeSupport& type,
                                                fdds::DataReaderListener* listener,
                                                std::uint32_t listen_mask) {
  const TopicSpec& spec = topicSpec(id);
  fdds::Topic* topic = topicFor(spec, type);
  fdds::DataReaderQos qos;
  if (subscriber_->get_datareader_qos_from_profile(std::string(spec.name), qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("data_reader profile \"" + std::string(spec.name) +
                             "\" is missing in " + profiles_file_.string());
  }
  if (const auto mismatches = qosMismatches(spec, qos); !mismatches.empty()) {
    throw std::runtime_error("data_reader profile in " + profiles_file_.string() +
                             " disagrees with the topic table:" + joined(mismatches));
  }
  fdds::DataReader* reader = subscriber_->create_datareader(
      topic, qos, listener,
      listener != nullptr ? fdds::StatusMask(listen_mask) : fdds::StatusMask::none());
  if (reader == nullptr) {
    throw std::runtime_error("Fast DDS refused a reader of " + std::string(spec.name) + " on " +
                             describe(domain_));
  }
  return reader;
}

void ParticipantCore::enableReader(fdds::DataReader* reader) {
  if (reader->enable() != ReturnCode_t::RETCODE_OK) {
    const std::string topic = reader->get_topicdescription()->get_name();
    deleteReader(reader);
    throw std::runtime_error("Fast DDS could not enable the reader of " + topic + " on " +
                             describe(domain_));
  }
}

void ParticipantCore::deleteWriter(fdds::DataWriter* writer) noexcept {
  if (writer != nullptr && publisher_ != nullptr &&
      publisher_->delete_datawriter(writer) != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "omni_dds: deleting a writer on %s failed\n", describe(domain_).c_str());
  }
}

void ParticipantCore::deleteReader(fdds::DataReader* reader) noexcept {
  if (reader != nullptr && subscriber_ != nullptr &&
      subscriber_->delete_datareader(reader) != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "omni_dds: deleting a reader on %s failed\n", describe(domain_).c_str());
  }
}

}  // namespace detail

Participant::Participant(const Domain& domain, const ParticipantOptions& options)
    : core_(std::make_shared<detail::ParticipantCore>(domain, options)) {}

Participant::~Participant() = default;

}  // namespace omni::dds

// Real Fast DDS between real processes: every topic type goes to a second process
// (omni_dds_peer) and comes back, the referee state reaches a process that started after it was
// written (transient local), a profile that disagrees with the topic table stops a process, and
// SIGINT/SIGTERM end a process cleanly. Every test runs on its own block of domain ids.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.hpp"
#include "dds/topic_types.hpp"
#include "dds/topics.hpp"
#include "dds/typed.hpp"
#include "support/child_process.hpp"
#include "support/domain_slot.hpp"
#include "support/samples.hpp"

namespace omni::dds {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using test::ChildProcess;
using test::DomainSlot;

constexpr milliseconds kMatchTimeout = seconds(10);
constexpr milliseconds kDataTimeout = seconds(10);
constexpr milliseconds kExitTimeout = seconds(10);

// The two ids of a test inside its reserved block: the parent writes on `in`, the peer echoes
// on `out`. Any two ids of the block serve; the block is the test's alone.
struct EchoDomains {
  Domain in;
  Domain out;
};

EchoDomains echoDomains(const DomainSlot& slot, DomainKind kind) {
  return {Domain{kind, slot.offset() + 3}, Domain{kind, slot.offset() + 4}};
}

std::vector<std::string> echoArgs(const TopicSpec& spec, const EchoDomains& d) {
  return {"echo", std::string(spec.name), std::string(toString(d.in.kind)), std::to_string(d.in.id),
          std::to_string(d.out.id)};
}

// Writes `sent` until it comes back on `reader` (a best-effort sample may be lost, and each side
// of a match learns of the other on its own time), and returns what came back first.
template <class T, class PubSubT>
std::optional<T> writeUntilEchoed(Writer<T, PubSubT>& writer, Reader<T, PubSubT>& reader,
                                  const T& sent) {
  const auto until = std::chrono::steady_clock::now() + kDataTimeout;
  while (std::chrono::steady_clock::now() < until) {
    writer.write(sent);
    if (reader.waitForData(milliseconds(100))) {
      if (std::optional<T> got = reader.take()) {
        return got;
      }
    }
  }
  return std::nullopt;
}

struct RoundTripCase {
  TopicId topic;
  DomainKind kind;
};

std::vector<RoundTripCase> allRoundTripCases() {
  std::vector<RoundTripCase> cases;
  for (const TopicSpec& spec : topicTable()) {
    for (const DomainKind kind : {DomainKind::Robot, DomainKind::Team, DomainKind::Field}) {
      if (carriedOn(spec, kind)) {
        cases.push_back({spec.id, kind});
      }
    }
  }
  return cases;
}

std::string caseName(const testing::TestParamInfo<RoundTripCase>& info) {
  std::string name(topicSpec(info.param.topic).name);
  for (char& c : name) {
    if (c == '/') {
      c = '_';
    }
  }
  return name + "_on_" + std::string(toString(info.param.kind));
}

class RoundTrip : public testing::TestWithParam<RoundTripCase> {};

// A sample written in this process, echoed by the peer, must come back byte for byte.
TEST_P(RoundTrip, SampleComesBackUnchangedFromASecondProcess) {
  const TopicSpec& spec = topicSpec(GetParam().topic);
  DomainSlot slot;
  const EchoDomains domains = echoDomains(slot, GetParam().kind);
  Participant in(domains.in,
                 {.profile = std::string(participantProfile(domains.in.kind, spec.large_samples)),
                  .name = "test in"});
  Participant out(domains.out, {.name = "test out"});
  ChildProcess peer(OMNI_DDS_PEER, echoArgs(spec, domains));

  visitTopic(spec.id, [&]<class T, class PubSubT>() {
    Writer<T, PubSubT> writer(in, spec.id);
    Reader<T, PubSubT> reader(out, spec.id);
    ASSERT_TRUE(writer.waitForMatch(kMatchTimeout)) << "the peer's reader never matched";
    ASSERT_TRUE(reader.waitForMatch(kMatchTimeout)) << "the peer's writer never matched";

    const T sent = test::makeSample<T>(static_cast<std::uint64_t>(spec.id) + 1);
    const std::vector<std::uint8_t> sent_bytes = test::cdrBytes<PubSubT>(sent);
    ASSERT_FALSE(sent_bytes.empty());
    // The sample must differ from a default one, or equality below would prove nothing.
    ASSERT_NE(sent_bytes, test::cdrBytes<PubSubT>(T{}));

    const std::optional<T> got = writeUntilEchoed(writer, reader, sent);
    ASSERT_TRUE(got.has_value()) << spec.name << " never came back";
    EXPECT_EQ(test::cdrBytes<PubSubT>(*got), sent_bytes);
  });

  const auto status = peer.stop(SIGTERM, kExitTimeout);
  EXPECT_TRUE(test::exitedWith(status, 0)) << "peer " << test::describeStatus(status);
}

INSTANTIATE_TEST_SUITE_P(AllTopics, RoundTrip, testing::ValuesIn(allRoundTripCases()), caseName);

// The whole 0.9 MB image arrives, not only a prefix or a fragment.
TEST(RoundTripImage, FullFrameArrives) {
  const TopicSpec& spec = topicSpec(TopicId::CameraImage);
  DomainSlot slot;
  const EchoDomains domains = echoDomains(slot, DomainKind::Robot);
  Participant in(domains.in, {.profile = std::string(participantProfile(DomainKind::Robot, true))});
  Participant out(domains.out);
  ChildProcess peer(OMNI_DDS_PEER, echoArgs(spec, domains));
  using Image = TopicTypes<TopicId::CameraImage>::Type;
  using ImagePubSub = TopicTypes<TopicId::CameraImage>::PubSub;
  Writer<Image, ImagePubSub> writer(in, spec.id);
  Reader<Image, ImagePubSub> reader(out, spec.id);
  ASSERT_TRUE(writer.waitForMatch(kMatchTimeout));
  ASSERT_TRUE(reader.waitForMatch(kMatchTimeout));

  const Image sent = test::makeSample<Image>(42);
  const std::optional<Image> got = writeUntilEchoed(writer, reader, sent);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->width(), 640U);
  EXPECT_EQ(got->height(), 480U);
  EXPECT_EQ(got->encoding(), "rgb8");
  ASSERT_EQ(got->data().size(), std::size_t{640} * 480 * 3);
  EXPECT_TRUE(got->data() == sent.data());

  const auto status = peer.stop(SIGTERM, kExitTimeout);
  EXPECT_TRUE(test::exitedWith(status, 0)) << "peer " << test::describeStatus(status);
}

class TransientLocal : public testing::TestWithParam<DomainKind> {};

// DESIGN §3: a robot that starts late still learns the current game state. The state is written
// while no reader exists; the peer process starts only afterwards, and its reader still gets it.
TEST_P(TransientLocal, ProcessStartedLateReceivesTheRefereeState) {
  const TopicSpec& spec = topicSpec(TopicId::RefereeState);
  DomainSlot slot;
  const EchoDomains domains = echoDomains(slot, GetParam());
  Participant in(domains.in);
  Participant out(domains.out);
  using State = TopicTypes<TopicId::RefereeState>::Type;
  using StatePubSub = TopicTypes<TopicId::RefereeState>::PubSub;
  Writer<State, StatePubSub> writer(in, spec.id);
  Reader<State, StatePubSub> reader(out, spec.id);

  const State sent = test::makeSample<State>(7);
  ASSERT_TRUE(writer.write(sent));
  ASSERT_EQ(writer.matchedReaders(), 0) << "a reader existed before the write";

  ChildProcess peer(OMNI_DDS_PEER, echoArgs(spec, domains));
  ASSERT_TRUE(reader.waitForData(kDataTimeout)) << "the late process never got the state";
  const std::optional<State> got = reader.take();
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(test::cdrBytes<StatePubSub>(*got), test::cdrBytes<StatePubSub>(sent));
  EXPECT_EQ(got->command_counter(), sent.command_counter());

  const auto status = peer.stop(SIGTERM, kExitTimeout);
  EXPECT_TRUE(test::exitedWith(status, 0)) << "peer " << test::describeStatus(status);
}

INSTANTIATE_TEST_SUITE_P(RobotAndTeamDomain, TransientLocal,
                         testing::Values(DomainKind::Robot, DomainKind::Team),
                         [](const testing::TestParamInfo<DomainKind>& info) {
                           return std::string(toString(info.param));
                         });

class Shutdown : public testing::TestWithParam<int> {};

// SIGINT and SIGTERM end the peer with exit 0, and its endpoints leave at once: the parent sees
// them unmatched long before the 20 s discovery lease could have expired, which only explicit
// deletion of the entities explains.
TEST_P(Shutdown, SignalEndsTheProcessCleanly) {
  const TopicSpec& spec = topicSpec(TopicId::RobotStatus);
  DomainSlot slot;
  const EchoDomains domains = echoDomains(slot, DomainKind::Robot);
  Participant in(domains.in);
  Participant out(domains.out);
  using Status = TopicTypes<TopicId::RobotStatus>::Type;
  using StatusPubSub = TopicTypes<TopicId::RobotStatus>::PubSub;
  Writer<Status, StatusPubSub> writer(in, spec.id);
  Reader<Status, StatusPubSub> reader(out, spec.id);
  ChildProcess peer(OMNI_DDS_PEER, echoArgs(spec, domains));
  ASSERT_TRUE(writer.waitForMatch(kMatchTimeout));
  ASSERT_TRUE(reader.waitForMatch(kMatchTimeout));
  // One echo proves the peer is in its main loop, with its handlers installed.
  ASSERT_TRUE(writeUntilEchoed(writer, reader, test::makeSample<Status>(3)).has_value());

  const auto status = peer.stop(GetParam(), kExitTimeout);
  EXPECT_TRUE(test::exitedWith(status, 0)) << "peer " << test::describeStatus(status);

  const auto until = std::chrono::steady_clock::now() + seconds(10);
  while ((writer.matchedReaders() > 0 || reader.matchedWriters() > 0) &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(milliseconds(5));
  }
  EXPECT_EQ(writer.matchedReaders(), 0);
  EXPECT_EQ(reader.matchedWriters(), 0);
}

INSTANTIATE_TEST_SUITE_P(SigintAndSigterm, Shutdown, testing::Values(SIGINT, SIGTERM),
                         [](const testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "sigint" : "sigterm");
                         });

// A process whose profiles file disagrees with the topic table refuses to start (exit 1)
// instead of running with QoS nobody reviewed.
TEST(ProfileCheck, ProcessWithADisagreeingProfileRefusesToStart) {
  std::ifstream in_file(OMNI_DDS_PROFILES_SOURCE);
  ASSERT_TRUE(in_file.good());
  std::stringstream buffer;
  buffer << in_file.rdbuf();
  std::string xml = buffer.str();
  // robot/drive's writer has a deadline of 100 ms, the first 100 ms period in its profile;
  // make it 200 ms.
  const auto writer = xml.find("<data_writer profile_name=\"robot/drive\">");
  ASSERT_NE(writer, std::string::npos);
  const std::string from = "<nanosec>100000000</nanosec>";
  const auto at = xml.find(from, writer);
  ASSERT_NE(at, std::string::npos);
  ASSERT_LT(at, xml.find("</data_writer>", writer)) << "robot/drive's writer has no 100 ms period";
  xml.replace(at, from.size(), "<nanosec>200000000</nanosec>");

  DomainSlot slot;
  const std::string stem = "/tmp/omni-dds-bad-profiles-" + std::to_string(::getpid());
  const std::string path = stem + ".xml";
  const std::string log = stem + ".stderr";
  {
    std::ofstream out_file(path);
    out_file << xml;
  }
  const EchoDomains domains = echoDomains(slot, DomainKind::Robot);
  ChildProcess peer(OMNI_DDS_PEER, echoArgs(topicSpec(TopicId::DriveCommand), domains),
                    {{kProfilesEnv, path}}, log);
  const auto status = peer.wait(kExitTimeout);
  std::stringstream message;
  message << std::ifstream(log).rdbuf();
  std::remove(path.c_str());
  std::remove(log.c_str());
  EXPECT_TRUE(test::exitedWith(status, 1)) << "peer " << test::describeStatus(status);
  EXPECT_NE(message.str().find("disagrees with the topic table"), std::string::npos)
      << message.str();
  EXPECT_NE(
      message.str().find("robot/drive: deadline is 0 s + 200000000 ns, the table says 100 ms"),
      std::string::npos)
      << message.str();
}

}  // namespace
}  // namespace omni::dds

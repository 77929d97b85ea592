// The configuration side of common/dds, checked in one process: the domain-id formula, the
// topic table against DESIGN §3, the XML profiles against the table, the type mapping, the
// profiles-file lookup and the SIGINT/SIGTERM latch.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/qos.hpp"
#include "dds/shutdown.hpp"
#include "dds/topic_types.hpp"
#include "dds/topics.hpp"
#include "dds/typed.hpp"
#include "msg/basic_types.h"
#include "msg/odometry.h"
#include "msg/robot_status.h"
#include "support/domain_slot.hpp"

namespace omni::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;
using std::chrono::milliseconds;

std::vector<int> idsOfBlock(int offset) {
  std::vector<int> ids{fieldDomain(offset).id};
  for (int team = 0; team < kTeamCount; ++team) {
    ids.push_back(teamDomain(team, offset).id);
    for (int robot = 1; robot <= kMaxRobotsPerTeam; ++robot) {
      ids.push_back(robotDomain(team, robot, offset).id);
    }
  }
  return ids;
}

// ---- domains ------------------------------------------------------------------------------

TEST(Domains, EveryIdOfAnOffsetIsDistinctAndInsideItsBlock) {
  for (const int offset : {0, kDomainsPerOffset, 5 * kDomainsPerOffset, kMaxDomainOffset}) {
    const std::vector<int> ids = idsOfBlock(offset);
    EXPECT_EQ(ids.size(), 19U);
    EXPECT_EQ(std::set<int>(ids.begin(), ids.end()).size(), ids.size()) << "offset " << offset;
    for (const int id : ids) {
      EXPECT_GE(id, offset);
      EXPECT_LT(id, offset + kDomainsPerOffset);
    }
  }
}

TEST(Domains, MatchTheDocumentedFormula) {
  EXPECT_EQ(fieldDomain(0).id, 0);
  EXPECT_EQ(teamDomain(0, 0).id, 1);
  EXPECT_EQ(teamDomain(1, 0).id, 2);
  EXPECT_EQ(robotDomain(0, 1, 0).id, 3);
  EXPECT_EQ(robotDomain(0, 8, 0).id, 10);
  EXPECT_EQ(robotDomain(1, 1, 0).id, 11);
  EXPECT_EQ(robotDomain(1, 8, 0).id, 18);
  EXPECT_EQ(robotDomain(0, 1, 19).id, 22);
  EXPECT_EQ(robotDomain(0, 3, 0).kind, DomainKind::Robot);
  EXPECT_EQ(teamDomain(1, 0).kind, DomainKind::Team);
  EXPECT_EQ(fieldDomain(0).kind, DomainKind::Field);
}

// The RTPS default port mapping: PB 7400 + DG 250 * domain + offset d3 11 + PG 2 * participant.
// The highest id must leave room for the participants of a host; one more would not fit at all.
TEST(Domains, HighestIdKeepsTheRtpsPortsValid) {
  const int highest = robotDomain(kTeamCount - 1, kMaxRobotsPerTeam, kMaxDomainOffset).id;
  EXPECT_LE(highest, kMaxDomainId);
  EXPECT_LT(7400 + 250 * highest + 11 + 2 * 31, 65536);
  EXPECT_GT(7400 + 250 * (kMaxDomainId + 1), 65535);
}

TEST(Domains, RejectBadTeamRobotAndOffset) {
  EXPECT_THROW(teamDomain(-1, 0), std::invalid_argument);
  EXPECT_THROW(teamDomain(2, 0), std::invalid_argument);
  EXPECT_THROW(robotDomain(0, 0, 0), std::invalid_argument);
  EXPECT_THROW(robotDomain(0, kMaxRobotsPerTeam + 1, 0), std::invalid_argument);
  EXPECT_THROW(fieldDomain(-1), std::invalid_argument);
  EXPECT_THROW(fieldDomain(kMaxDomainOffset + 1), std::invalid_argument);
  EXPECT_NO_THROW(fieldDomain(kMaxDomainOffset));
}

TEST(Domains, OffsetComesFromTheEnvironment) {
  ::unsetenv(kDomainOffsetEnv);
  EXPECT_EQ(domainOffsetFromEnvironment(), 0);
  ::setenv(kDomainOffsetEnv, "38", 1);
  EXPECT_EQ(robotDomain(0, 1).id, 41);
  EXPECT_EQ(teamDomain(1).id, 40);
  EXPECT_EQ(fieldDomain().id, 38);
  for (const char* bad : {"abc", "-1", "215", " 5", "5 ", "1e2"}) {
    ::setenv(kDomainOffsetEnv, bad, 1);
    EXPECT_THROW(domainOffsetFromEnvironment(), std::invalid_argument) << bad;
  }
  ::unsetenv(kDomainOffsetEnv);
}

TEST(Domains, AgreeWithTheIdlConstants) {
  EXPECT_EQ(static_cast<int>(msg::MAX_ROBOTS_PER_TEAM), kMaxRobotsPerTeam);
  EXPECT_EQ(static_cast<int>(msg::TEAM_LEVEL_ROBOT), 0);
  EXPECT_GE(static_cast<int>(msg::NO_TEAM), kTeamCount);
  // The per-wheel arrays spell their size as a literal (see basic_types.idl).
  EXPECT_EQ(msg::Odometry().wheel_speeds().size(), msg::WHEEL_COUNT);
  EXPECT_EQ(msg::RobotStatus().motor_temperatures().size(), msg::WHEEL_COUNT);
}

// ---- topic table --------------------------------------------------------------------------

TEST(TopicTable, NamesAreUniqueAndFindable) {
  std::set<std::string_view> names;
  for (const TopicSpec& spec : topicTable()) {
    EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
    ASSERT_NE(findTopic(spec.name), nullptr);
    EXPECT_EQ(findTopic(spec.name)->id, spec.id);
    EXPECT_EQ(&topicSpec(spec.id), &spec);
    EXPECT_NE(spec.domains, 0) << spec.name << " is carried nowhere";
  }
  EXPECT_EQ(names.size(), kTopicCount);
  EXPECT_EQ(findTopic("no/such/topic"), nullptr);
}

// The rules of DESIGN §3, restated independently of the table.
TEST(TopicTable, FollowsTheDesignQosRules) {
  for (const TopicId id :
       {TopicId::CameraImage, TopicId::VisionFeatures, TopicId::Odometry, TopicId::RobotStatus}) {
    const TopicQos& q = topicSpec(id).qos;
    EXPECT_EQ(q.reliability, Reliability::BestEffort) << topicSpec(id).name;
    EXPECT_EQ(q.history_depth, 1) << topicSpec(id).name;
  }
  const TopicQos& drive = topicSpec(TopicId::DriveCommand).qos;
  EXPECT_EQ(drive.reliability, Reliability::Reliable);
  EXPECT_EQ(drive.history_depth, 1);
  ASSERT_TRUE(drive.deadline.has_value());
  EXPECT_GT(*drive.deadline, milliseconds(20)) << "the deadline must allow one 20 ms cycle";

  const TopicQos& referee = topicSpec(TopicId::RefereeState).qos;
  EXPECT_EQ(referee.reliability, Reliability::Reliable);
  EXPECT_EQ(referee.durability, Durability::TransientLocal);
  EXPECT_EQ(referee.history_depth, 1);

  const TopicQos& mates = topicSpec(TopicId::TeamMates).qos;
  EXPECT_EQ(mates.reliability, Reliability::BestEffort);
  EXPECT_EQ(mates.history_depth, 1);
  EXPECT_EQ(mates.lifespan, milliseconds(1000));
}

TEST(TopicTable, ImagesNeverLeaveTheRobot) {
  const TopicSpec& image = topicSpec(TopicId::CameraImage);
  EXPECT_TRUE(image.large_samples);
  EXPECT_TRUE(carriedOn(image, DomainKind::Robot));
  EXPECT_FALSE(carriedOn(image, DomainKind::Team));
  EXPECT_FALSE(carriedOn(image, DomainKind::Field));
  EXPECT_TRUE(carriedOn(topicSpec(TopicId::RefereeState), DomainKind::Team));
  EXPECT_TRUE(carriedOn(topicSpec(TopicId::TeamMates), DomainKind::Team));
}

TEST(TopicTable, TypeNamesAreTheGeneratedOnes) {
  for (const TopicSpec& spec : topicTable()) {
    visitTopic(spec.id, [&]<class T, class PubSubT>() {
      PubSubT type;
      EXPECT_EQ(type.getName(), spec.type_name) << spec.name;
    });
  }
}

// Team mate state is kept per robot: one keep-last-1 instance per (team, robot) key.
TEST(TopicTable, TeamMatesAndHealthAreKeyed) {
  EXPECT_TRUE(TopicTypes<TopicId::TeamMates>::PubSub().m_isGetKeyDefined);
  EXPECT_TRUE(TopicTypes<TopicId::Health>::PubSub().m_isGetKeyDefined);
  EXPECT_FALSE(TopicTypes<TopicId::DriveCommand>::PubSub().m_isGetKeyDefined);
}

// ---- XML profiles against the table -------------------------------------------------------

// A participant on the test's own block of domain ids; only the profiles are looked at.
class Profiles : public testing::Test {
 protected:
  test::DomainSlot slot_;
  Participant participant_{Domain{DomainKind::Robot, slot_.offset()}};
};

TEST_F(Profiles, EveryTopicsWriterAndReaderProfileAgreesWithTheTable) {
  fdds::Publisher* pub = participant_.native().create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = participant_.native().create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  ASSERT_NE(pub, nullptr);
  ASSERT_NE(sub, nullptr);
  for (const TopicSpec& spec : topicTable()) {
    fdds::DataWriterQos wq;
    ASSERT_EQ(pub->get_datawriter_qos_from_profile(std::string(spec.name), wq),
              ReturnCode_t::RETCODE_OK)
        << "no data_writer profile " << spec.name;
    for (const std::string& m : qosMismatches(spec, wq)) {
      ADD_FAILURE() << "data_writer " << m;
    }
    fdds::DataReaderQos rq;
    ASSERT_EQ(sub->get_datareader_qos_from_profile(std::string(spec.name), rq),
              ReturnCode_t::RETCODE_OK)
        << "no data_reader profile " << spec.name;
    for (const std::string& m : qosMismatches(spec, rq)) {
      ADD_FAILURE() << "data_reader " << m;
    }
  }
}

// The parsed values themselves, checked against literal numbers rather than the comparison.
TEST_F(Profiles, ParsedValuesAreTheIntendedOnes) {
  fdds::Publisher* pub = participant_.native().create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* sub = participant_.native().create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataWriterQos drive;
  ASSERT_EQ(pub->get_datawriter_qos_from_profile("robot/drive", drive), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(drive.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(drive.deadline().period.seconds, 0);
  EXPECT_EQ(drive.deadline().period.nanosec, 100'000'000U);
  EXPECT_EQ(drive.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(drive.history().depth, 1);

  fdds::DataReaderQos referee;
  ASSERT_EQ(sub->get_datareader_qos_from_profile("referee/state", referee),
            ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(referee.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(referee.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);

  fdds::DataWriterQos mates;
  ASSERT_EQ(pub->get_datawriter_qos_from_profile("team/mates", mates), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(mates.lifespan().duration.seconds, 1);
  EXPECT_EQ(mates.lifespan().duration.nanosec, 0U);
  EXPECT_EQ(mates.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);

  EXPECT_EQ(drive.data_sharing().kind(), fdds::OFF);

  fdds::DataReaderQos image;
  ASSERT_EQ(sub->get_datareader_qos_from_profile("camera/image", image), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(image.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(image.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
}

TEST_F(Profiles, FileHoldsNoProfileForAnUnknownTopic) {
  std::ifstream file(participant_.profilesFile());
  std::stringstream text;
  text << file.rdbuf();
  const std::string xml = text.str();
  // A plain scan rather than std::regex: GCC 12 reports a false maybe-uninitialized inside
  // <regex> when sanitizers are on.
  int count = 0;
  for (const std::string tag : {"<data_writer profile_name=\"", "<data_reader profile_name=\""}) {
    for (auto at = xml.find(tag); at != std::string::npos; at = xml.find(tag, at + 1)) {
      const auto begin = at + tag.size();
      const std::string name = xml.substr(begin, xml.find('"', begin) - begin);
      ++count;
      EXPECT_NE(findTopic(name), nullptr) << "profile for unknown topic " << name;
    }
  }
  EXPECT_EQ(count, static_cast<int>(2 * kTopicCount));
}

// Robot and field domains stay on the host: shared memory plus UDP on 127.0.0.1 only. Only the
// image writers' profile pays for a large segment.
TEST_F(Profiles, RobotAndFieldParticipantsUseOnlyHostLocalTransports) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  struct Expected {
    std::string_view profile;
    bool large_segment;
  };
  for (const Expected& e : {Expected{participantProfile(DomainKind::Robot), false},
                            Expected{participantProfile(DomainKind::Robot, true), true},
                            Expected{participantProfile(DomainKind::Field), false}}) {
    fdds::DomainParticipantQos qos;
    ASSERT_EQ(factory->get_participant_qos_from_profile(std::string(e.profile), qos),
              ReturnCode_t::RETCODE_OK)
        << e.profile;
    EXPECT_FALSE(qos.transport().use_builtin_transports);
    bool has_shm = false;
    bool has_udp = false;
    for (const auto& transport : qos.transport().user_transports) {
      if (const auto* shm =
              dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(
                  transport.get())) {
        has_shm = true;
        if (e.large_segment) {
          EXPECT_GE(shm->segment_size(), kLargeSampleSegmentBytes) << e.profile;
        } else {
          EXPECT_LE(shm->segment_size(), 1024U * 1024U) << e.profile << ": memory for nothing";
        }
      } else if (const auto* udp =
                     dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(
                         transport.get())) {
        has_udp = true;
        EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"}) << e.profile;
      } else {
        ADD_FAILURE() << "unexpected transport in " << e.profile;
      }
    }
    EXPECT_TRUE(has_shm) << e.profile;
    EXPECT_TRUE(has_udp) << e.profile;
  }
  fdds::DomainParticipantQos team;
  ASSERT_EQ(factory->get_participant_qos_from_profile(
                std::string(participantProfile(DomainKind::Team)), team),
            ReturnCode_t::RETCODE_OK);
  EXPECT_TRUE(team.transport().use_builtin_transports);
}

// Every participant announces itself often enough that one lost announcement costs little at
// the start of a lockstep match (deploy/dds/omniteam_profiles.xml).
TEST_F(Profiles, EveryParticipantAnnouncesItself20TimesAt100MsThenEverySecond) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  for (const std::string_view profile :
       {participantProfile(DomainKind::Robot), participantProfile(DomainKind::Robot, true),
        participantProfile(DomainKind::Field), participantProfile(DomainKind::Team)}) {
    fdds::DomainParticipantQos qos;
    ASSERT_EQ(factory->get_participant_qos_from_profile(std::string(profile), qos), ReturnCode_t::RETCODE_OK);
    const auto& discovery = qos.wire_protocol().builtin.discovery_config;
    EXPECT_EQ(discovery.initial_announcements.count, 20U) << profile;
    EXPECT_EQ(discovery.initial_announcements.period, eprosima::fastrtps::Duration_t(0, 100'000'000)) << profile;
    EXPECT_EQ(discovery.leaseDuration_announcementperiod, eprosima::fastrtps::Duration_t(1, 0)) << profile;
  }
}

// Wiring errors surface when the entity is created, not as silence on the wire.
TEST_F(Profiles, WrongDomainOrWrongTypeIsRejected) {
  using Image = TopicTypes<TopicId::CameraImage>::Type;
  using ImagePubSub = TopicTypes<TopicId::CameraImage>::PubSub;
  using Drive = TopicTypes<TopicId::DriveCommand>::Type;
  using DrivePubSub = TopicTypes<TopicId::DriveCommand>::PubSub;
  Participant team(Domain{DomainKind::Team, slot_.offset() + 1});
  EXPECT_THROW((Writer<Image, ImagePubSub>(team, TopicId::CameraImage)), std::invalid_argument);
  EXPECT_THROW((Writer<Drive, DrivePubSub>(participant_, TopicId::Odometry)),
               std::invalid_argument);
  EXPECT_THROW((Reader<Drive, DrivePubSub>(participant_, TopicId::Odometry)),
               std::invalid_argument);
  EXPECT_NO_THROW((Writer<Drive, DrivePubSub>(participant_, TopicId::DriveCommand)));
  // Images need the image writers' profile; reading them does not.
  EXPECT_THROW((Writer<Image, ImagePubSub>(participant_, TopicId::CameraImage)),
               std::invalid_argument);
  EXPECT_NO_THROW((Reader<Image, ImagePubSub>(participant_, TopicId::CameraImage)));
  Participant images(Domain{DomainKind::Robot, slot_.offset() + 2},
                     {.profile = std::string(participantProfile(DomainKind::Robot, true))});
  EXPECT_NO_THROW((Writer<Image, ImagePubSub>(images, TopicId::CameraImage)));
}

// ---- the comparison itself ----------------------------------------------------------------

TEST(QosMismatches, ReportEachDifferingPolicy) {
  const TopicSpec& image = topicSpec(TopicId::CameraImage);
  // Fast DDS 2.9's writer default is reliable and transient local (not volatile, unlike the DDS
  // standard), keep last 1, data sharing automatic: three differences from the image stream.
  fdds::DataWriterQos writer;
  const auto image_diff = qosMismatches(image, writer);
  ASSERT_EQ(image_diff.size(), 3U);
  EXPECT_NE(image_diff[0].find("reliability is reliable"), std::string::npos) << image_diff[0];
  EXPECT_NE(image_diff[1].find("durability is transient local"), std::string::npos)
      << image_diff[1];
  EXPECT_NE(image_diff[2].find("data sharing"), std::string::npos) << image_diff[2];

  const TopicSpec& drive = topicSpec(TopicId::DriveCommand);
  fdds::DataReaderQos reader;
  reader.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  reader.deadline().period = eprosima::fastrtps::Duration_t(0, 100'000'000);
  reader.data_sharing().off();
  EXPECT_TRUE(qosMismatches(drive, reader).empty());
  reader.deadline().period = eprosima::fastrtps::Duration_t(0, 200'000'000);
  reader.history().depth = 2;
  reader.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  reader.lifespan().duration = eprosima::fastrtps::Duration_t(1, 0);
  EXPECT_EQ(qosMismatches(drive, reader).size(), 4U);
  reader.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  EXPECT_EQ(qosMismatches(drive, reader).size(), 4U);
}

// ---- profiles file lookup -----------------------------------------------------------------

TEST(ProfilesFile, ExplicitPathThenEnvironmentThenDefault) {
  ::unsetenv(kProfilesEnv);
  const std::filesystem::path fallback = resolveProfilesFile();
  EXPECT_EQ(fallback.filename(), kProfilesFileName);
  EXPECT_TRUE(std::filesystem::is_regular_file(fallback));
  EXPECT_EQ(std::filesystem::canonical(fallback),
            std::filesystem::canonical(OMNI_DDS_PROFILES_SOURCE));

  EXPECT_EQ(resolveProfilesFile(OMNI_DDS_PROFILES_SOURCE), OMNI_DDS_PROFILES_SOURCE);
  EXPECT_THROW(resolveProfilesFile("/nonexistent/omni.xml"), std::runtime_error);

  ::setenv(kProfilesEnv, OMNI_DDS_PROFILES_SOURCE, 1);
  EXPECT_EQ(resolveProfilesFile(), OMNI_DDS_PROFILES_SOURCE);
  ::setenv(kProfilesEnv, "/nonexistent/omni.xml", 1);
  EXPECT_THROW(resolveProfilesFile(), std::runtime_error);
  ::unsetenv(kProfilesEnv);
}

// ---- shutdown latch -----------------------------------------------------------------------

TEST(ShutdownSignal, SigtermSetsTheFlagAndTheEventfd) {
  ShutdownSignal shutdown;
  EXPECT_FALSE(shutdown.requested());
  EXPECT_FALSE(shutdown.waitFor(std::chrono::milliseconds(0)));
  ASSERT_EQ(::raise(SIGTERM), 0);
  EXPECT_TRUE(shutdown.requested());
  EXPECT_EQ(shutdown.signalNumber(), SIGTERM);
  EXPECT_TRUE(shutdown.waitFor(std::chrono::hours(1)));  // returns at once
  pollfd entry{shutdown.fd(), POLLIN, 0};
  EXPECT_EQ(::poll(&entry, 1, 0), 1);
}

TEST(ShutdownSignal, SigintToo) {
  ShutdownSignal shutdown;
  ASSERT_EQ(::raise(SIGINT), 0);
  EXPECT_TRUE(shutdown.requested());
  EXPECT_EQ(shutdown.signalNumber(), SIGINT);
}

TEST(ShutdownSignal, OnlyOneAtATimeAndHandlersAreRestored) {
  struct sigaction before {};
  ::sigaction(SIGTERM, nullptr, &before);
  {
    ShutdownSignal shutdown;
    EXPECT_THROW(ShutdownSignal(), std::logic_error);
    shutdown.request();
    EXPECT_TRUE(shutdown.requested());
    EXPECT_EQ(shutdown.signalNumber(), 0);
  }
  struct sigaction after {};
  ::sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  ShutdownSignal again;  // a new one may be created once the old one is gone
  EXPECT_FALSE(again.requested());
}

}  // namespace
}  // namespace omni::dds

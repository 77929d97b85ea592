// One simulated robot through all seven processes (field_sim + the robot's six), in lockstep,
// the motor board emulated on a pty: path following, the drive-command deadline, bad config,
// and bad messages.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "core/paths/eight_path.hpp"
#include "dds/domains.hpp"
#include "dds/typed.hpp"
#include "msg/drive_commandPubSubTypes.h"
#include "msg/healthPubSubTypes.h"
#include "msg/simPubSubTypes.h"
#include "path_scorer.hpp"
#include "process/child_process.hpp"
#include "stack_launcher.hpp"
#include "support/domain_slot.hpp"

namespace omni {
namespace {

using namespace std::chrono_literals;
using TruthReader = dds::Reader<msg::SimTruth, msg::SimTruthPubSubType>;

tools::LaunchOptions eightPathLaunch(int offset, const std::string& name) {
  tools::LaunchOptions o;
  o.bin_dir = OMNI_BIN_DIR;
  o.domain_offset = offset;
  o.log_dir = std::string(OMNI_TEST_LOG_DIR) + "/" + name;
  tools::SimRobot r;
  const core::EightPath eight = core::EightPath::pathFollowing();
  r.start = {eight.at(0.0).position.x(), eight.at(0.0).position.y(), 0.0};
  r.overrides = {"tactics.path=eight", "tactics.controller=op", "tactics.orientation=constant"};
  o.robots = {r};
  o.field_overrides = {"field_sim.field=lab", "field_sim.ball=[2.2,1.9]"};
  return o;
}

// Takes ground truth until `until` simulated seconds (or a wall timeout), calling `each`.
template <class F>
double follow(TruthReader& truth, double until, std::chrono::seconds wall_timeout, F&& each) {
  const auto deadline = std::chrono::steady_clock::now() + wall_timeout;
  double t = 0.0;
  while (t < until && std::chrono::steady_clock::now() < deadline) {
    if (!truth.waitForData(200ms)) continue;
    for (const msg::SimTruth& s : truth.takeAll()) {
      if (s.robots().empty()) continue;
      t = static_cast<double>(s.sim_time_ns()) * 1e-9;
      each(s);
    }
  }
  return t;
}

TEST(OneRobotStack, FollowsTheEightPathThroughAllProcesses) {
  test::DomainSlot slot;
  dds::Participant field(dds::fieldDomain(slot.offset()));
  TruthReader truth(field, dds::TopicId::SimTruth);
  auto path = std::make_shared<core::EightPath>(core::EightPath::pathFollowing());
  tools::PathScorer scorer(path, false, 1.0);
  tools::StackLauncher stack(eightPathLaunch(slot.offset(), "eight"));
  double travelled = 0.0;
  std::optional<core::Pose2> last;
  const double t = follow(truth, 20.0, 240s, [&](const msg::SimTruth& s) {
    const auto& r = s.robots()[0];
    const core::Pose2 pose{r.pose().x(), r.pose().y(), r.pose().theta()};
    if (last) travelled += (pose.position() - last->position()).norm();
    last = pose;
    scorer.add(static_cast<double>(s.sim_time_ns()) * 1e-9, pose,
               {r.wheel_actual()[0], r.wheel_actual()[1], r.wheel_actual()[2]},
               {r.wheel_commanded()[0], r.wheel_commanded()[1], r.wheel_commanded()[2]});
  });
  ASSERT_GE(t, 20.0) << "the simulation stalled at " << t << " s; processes exited: "
                     << (stack.exited().empty() ? "none" : stack.exited().front());
  EXPECT_TRUE(stack.exited().empty());
  EXPECT_LT(scorer.metrics().maxDistanceError(), 0.3);
  EXPECT_GT(travelled, 15.0);  // about v_d · t: it really drove the path
}

TEST(OneRobotStack, KillingTacticsStopsTheWheelsWithin100ms) {
  test::DomainSlot slot;
  dds::Participant field(dds::fieldDomain(slot.offset()));
  TruthReader truth(field, dds::TopicId::SimTruth);
  tools::StackLauncher stack(eightPathLaunch(slot.offset(), "deadline"));
  // Drive a while, then kill tactics and watch the commanded wheel speeds.
  follow(truth, 3.0, 120s, [](const msg::SimTruth&) {});
  // Ticks that came while follow() returned would otherwise count as after the kill (at 25
  // simulated seconds per wall second, a few): the first tick taken below is the kill's.
  truth.takeAll();
  ASSERT_TRUE(stack.signal("tactics_t0r1", SIGKILL));
  std::optional<double> killed_at, stopped_at;
  follow(truth, 1e9, 30s, [&](const msg::SimTruth& s) {
    const double t = static_cast<double>(s.sim_time_ns()) * 1e-9;
    if (!killed_at) killed_at = t;
    const auto& w = s.robots()[0].wheel_commanded();
    const double max = std::max({std::abs(w[0]), std::abs(w[1]), std::abs(w[2])});
    if (!stopped_at && max == 0.0) stopped_at = t;
    if (stopped_at && t > *stopped_at + 1.0) {
      EXPECT_EQ(max, 0.0) << "the wheels started again at " << t << " s";
    }
  });
  ASSERT_TRUE(killed_at.has_value());
  ASSERT_TRUE(stopped_at.has_value()) << "the wheels never stopped";
  // The last command before the kill may be up to one tick older than the first tick seen after.
  EXPECT_LE(*stopped_at - *killed_at, 0.1 + 0.02 + 1e-9);
}

TEST(OneRobotStack, MalformedConfigGivesOneLineAndExitCode2) {
  const std::string file = std::string(OMNI_TEST_LOG_DIR) + "/bad_robot.yaml";
  std::filesystem::create_directories(OMNI_TEST_LOG_DIR);
  std::ofstream(file) << "robot: 1\ntactics:\n  controller: xx\n";
  const std::string err = std::string(OMNI_TEST_LOG_DIR) + "/bad_config.err";
  process::ChildProcess p(std::string(OMNI_BIN_DIR) + "/tactics", {"--config", file}, {}, err);
  const auto status = p.wait(20s);
  EXPECT_TRUE(process::exitedWith(status, 2)) << process::describeStatus(status);
  std::ifstream in(err);
  std::string line, rest;
  std::getline(in, line);
  EXPECT_NE(line.find("bad_robot.yaml:3"), std::string::npos) << line;
  EXPECT_NE(line.find("tactics.controller"), std::string::npos) << line;
  EXPECT_FALSE(std::getline(in, rest)) << "more than one line: " << rest;
}

TEST(OneRobotStack, InvalidDriveCommandsAreDroppedAndCounted) {
  test::DomainSlot slot;
  dds::Participant field(dds::fieldDomain(slot.offset()));
  dds::Participant robot(dds::robotDomain(0, 1, slot.offset()));
  TruthReader truth(field, dds::TopicId::SimTruth);
  dds::Reader<msg::Health, msg::HealthPubSubType> health(robot, dds::TopicId::Health);
  dds::Writer<msg::DriveCommand, msg::DriveCommandPubSubType> drive(robot, dds::TopicId::DriveCommand);
  // field_sim, image_server (the tick into the robot domain) and robot_server: this test is the
  // robot's tactics, and it lies.
  tools::LaunchOptions o = eightPathLaunch(slot.offset(), "invalid");
  const std::map<std::string, std::string> env{{"OMNI_DOMAIN_OFFSET", std::to_string(slot.offset())}};
  process::ChildProcess sim(std::string(OMNI_BIN_DIR) + "/field_sim",
                            {"--set", "time.mode=lockstep", "--set", "field_sim.lockstep_timeout_ms=20",
                             "--set", "field_sim.field=lab"},
                            env, o.log_dir.string() + "_field_sim.log");
  process::ChildProcess server(std::string(OMNI_BIN_DIR) + "/robot_server",
                               {"--team", "0", "--robot", "1", "--sim", "--set", "time.mode=lockstep"},
                               env, o.log_dir.string() + "_robot_server.log");
  process::ChildProcess camera(std::string(OMNI_BIN_DIR) + "/image_server",
                               {"--team", "0", "--robot", "1", "--sim", "--set", "time.mode=lockstep"},
                               env, o.log_dir.string() + "_image_server.log");
  ASSERT_TRUE(drive.waitForMatch(30s));
  std::uint64_t invalid = 0;
  double max_wheel = 0.0;
  std::uint32_t seq = 1;
  follow(truth, 3.0, 60s, [&](const msg::SimTruth& s) {
    msg::DriveCommand c;
    c.robot(1);
    c.seq(seq++);
    c.stamp_ns(s.sim_time_ns());
    c.vx(std::nan(""));
    c.vy(seq % 2 ? std::numeric_limits<double>::infinity() : 0.5);
    c.omega(100.0);
    drive.write(c);
    for (const auto& w : s.robots()[0].wheel_commanded()) max_wheel = std::max(max_wheel, std::abs(w));
    for (const msg::Health& h : health.takeAll()) {
      if (h.process() == "robot_server") invalid = std::max(invalid, h.invalid_messages());
    }
  });
  EXPECT_EQ(max_wheel, 0.0) << "an invalid command reached the wheels";
  for (int i = 0; i < 50 && invalid == 0; ++i) {
    health.waitForData(100ms);
    for (const msg::Health& h : health.takeAll()) {
      if (h.process() == "robot_server") invalid = std::max(invalid, h.invalid_messages());
    }
  }
  EXPECT_GT(invalid, 0u) << "robot_server's health never counted the invalid commands";
}

}  // namespace
}  // namespace omni

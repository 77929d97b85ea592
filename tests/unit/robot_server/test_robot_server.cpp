// RobotServer against a recording fake board: the drive pipeline (validation, allocation,
// inverse kinematics), the command deadline in both time modes, kicks, odometry, status and
// board faults.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/kinematics/three_wheel.hpp"
#include "fake_board.hpp"
#include "robot_server/robot_server.hpp"

namespace omni::robot_server {
namespace {

using testing::FakeBoard;

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTick = 20 * kMs;
constexpr int kRobot = 2;

msg::DriveCommand command(std::int64_t stamp, double vx, double vy, double omega, int kick = 0) {
  static std::uint32_t seq = 0;
  msg::DriveCommand c;
  c.robot(kRobot);
  c.seq(seq++);
  c.stamp_ns(stamp);
  c.vx(vx);
  c.vy(vy);
  c.omega(omega);
  c.kick_strength(static_cast<std::uint8_t>(kick));
  return c;
}

msg::SimTick tick(std::int64_t t) {
  msg::SimTick m;
  m.tick(static_cast<std::uint64_t>(t / kTick));
  m.sim_time_ns(t);
  return m;
}

RobotServerConfig config(bool lockstep) {
  RobotServerConfig c;
  c.robot = kRobot;
  c.lockstep = lockstep;
  return c;
}

class RobotServerTest : public ::testing::Test {
 protected:
  explicit RobotServerTest(bool lockstep = true) : server(config(lockstep), board, health) {}

  std::uint64_t counter(std::string_view name) const { return health.snapshot(0).counter(name); }

  FakeBoard board;
  frame::HealthStats health{"robot_server"};
  RobotServer server;
};

class RealtimeRobotServerTest : public RobotServerTest {
 protected:
  RealtimeRobotServerTest() : RobotServerTest(false) {}
};

void expectWheels(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got(i), want(i), 1e-12) << "wheel " << i + 1;
}

TEST_F(RobotServerTest, CommandRunsOneCycleWithTheInverseKinematicsWheelSpeeds) {
  const auto out = server.onDriveCommand(command(5 * kTick, 0.5, 0.2, 0.5), 0);
  EXPECT_TRUE(out.accepted);
  EXPECT_TRUE(out.cycled);
  ASSERT_EQ(board.cycles.size(), 1u);
  EXPECT_EQ(board.cycles[0].now_ns, 5 * kTick) << "lockstep: now is the command's stamp";
  expectWheels(board.cycles[0].wheels, core::inverseKinematicsRobot(core::RobotGeometry::fieldPlayer(),
                                                                    Eigen::Vector3d(0.5, 0.2, 0.5)));
  EXPECT_EQ(board.cycles[0].kick, 0);
  EXPECT_EQ(counter(kSaturatedCommands), 0u);
}

TEST_F(RobotServerTest, SaturationKeepsEveryWheelWithinTheLimitAndTheTranslation) {
  const core::RobotGeometry g = core::RobotGeometry::fieldPlayer();
  const Eigen::Vector3d desired(1.2, -0.6, 15.0);  // rotation alone would need 2.9 m/s
  server.onDriveCommand(command(0, desired.x(), desired.y(), desired.z()), 0);
  ASSERT_EQ(board.cycles.size(), 1u);
  const Eigen::Vector3d w = board.cycles[0].wheels;
  EXPECT_LE(w.cwiseAbs().maxCoeff(), 1.9 + 1e-12);
  EXPECT_EQ(counter(kSaturatedCommands), 1u);
  // Translation priority: the wheels still produce the desired translation.
  const Eigen::Vector3d v = core::forwardKinematicsRobot(g, w);
  EXPECT_NEAR(v.x(), desired.x(), 1e-9);
  EXPECT_NEAR(v.y(), desired.y(), 1e-9);
  EXPECT_LT(v.z(), desired.z());
  // Beyond what any direction allows: still within the limit.
  server.onDriveCommand(command(kTick, 4.0, 3.0, -20.0), 0);
  EXPECT_LE(board.cycles.back().wheels.cwiseAbs().maxCoeff(), 1.9 + 1e-12);
}

TEST(RobotServerPriority, RotationPriorityKeepsOmega) {
  FakeBoard board;
  frame::HealthStats health("robot_server");
  RobotServerConfig c = config(true);
  c.priority = core::MotionPriority::kRotation;
  RobotServer server(c, board, health);
  server.onDriveCommand(command(0, 2.0, 0.0, 5.0), 0);
  ASSERT_EQ(board.cycles.size(), 1u);
  const Eigen::Vector3d w = board.cycles[0].wheels;
  EXPECT_LE(w.cwiseAbs().maxCoeff(), 1.9 + 1e-12);
  const Eigen::Vector3d v = core::forwardKinematicsRobot(core::RobotGeometry::fieldPlayer(), w);
  EXPECT_NEAR(v.z(), 5.0, 1e-9);
  EXPECT_LT(v.x(), 2.0);
}

TEST_F(RobotServerTest, InvalidCommandsAreDroppedCountedAndNeverSent) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  server.onDriveCommand(command(0, 0.3, 0.0, 0.0), 0);
  ASSERT_EQ(board.cycles.size(), 1u);
  msg::DriveCommand other_robot = command(kTick, 0.1, 0.0, 0.0);
  other_robot.robot(kRobot + 1);
  const std::vector<msg::DriveCommand> bad = {
      command(kTick, nan, 0.0, 0.0),  command(kTick, 0.0, inf, 0.0), command(kTick, 0.0, 0.0, -inf),
      command(kTick, 4.0, 3.5, 0.0),  command(kTick, 0.0, 0.0, 20.5), command(kTick, 0.0, 0.0, 0.0, 129),
      command(-kTick, 0.1, 0.0, 0.0), other_robot};
  for (const msg::DriveCommand& c : bad) {
    const auto out = server.onDriveCommand(c, 0);
    EXPECT_FALSE(out.accepted);
    EXPECT_FALSE(out.cycled);
    EXPECT_TRUE(out.rejected.has_value());
  }
  EXPECT_EQ(board.cycles.size(), 1u) << "no cycle for a bad command";
  EXPECT_EQ(counter(frame::kInvalidMessages), bad.size());
  for (const auto& c : board.cycles) EXPECT_TRUE(c.wheels.allFinite());
  // Exactly at the limits is fine.
  EXPECT_TRUE(server.onDriveCommand(command(kTick, 3.0, 4.0, 20.0, 128), 0).accepted);
  EXPECT_EQ(board.cycles.size(), 2u);
  EXPECT_EQ(board.cycles[1].kick, 128);
}

TEST_F(RobotServerTest, OlderOrLateCommandsAreDropped) {
  server.onDriveCommand(command(10 * kTick, 0.3, 0.0, 0.0), 0);
  EXPECT_FALSE(server.onDriveCommand(command(9 * kTick, 0.3, 0.0, 0.0), 0).accepted);
  // Ticks move on; a command older than the newest time minus the timeout is too late.
  server.onTick(tick(20 * kTick));
  EXPECT_FALSE(server.onDriveCommand(command(14 * kTick, 0.3, 0.0, 0.0), 0).accepted);
  EXPECT_EQ(counter(frame::kDroppedMessages), 2u);
  EXPECT_EQ(counter(frame::kInvalidMessages), 0u);
  // Within the timeout it still counts, run at the board's current time (never backwards).
  EXPECT_TRUE(server.onDriveCommand(command(16 * kTick, 0.3, 0.0, 0.0), 0).accepted);
  EXPECT_EQ(board.cycles.back().now_ns, 20 * kTick);
  for (std::size_t i = 1; i < board.cycles.size(); ++i) {
    EXPECT_GE(board.cycles[i].now_ns, board.cycles[i - 1].now_ns);
  }
}

TEST_F(RobotServerTest, TicksWithoutCommandsRunZeroCyclesOncePerTick) {
  server.onTick(tick(0));
  server.onTick(tick(kTick));
  server.onTick(tick(kTick));  // the same tick again (a reader rejoining): no second cycle
  ASSERT_EQ(board.cycles.size(), 2u);
  EXPECT_EQ(board.cycles[0].now_ns, 0);
  EXPECT_EQ(board.cycles[1].now_ns, kTick);
  for (const auto& c : board.cycles) EXPECT_EQ(c.wheels, Eigen::Vector3d::Zero());
}

TEST(RobotServerGrace, AStaleTickWaitsItsGraceForACommandBeforeTheZeroAnswer) {
  // A slow tactics (starting up, a long solve) must hold the simulation: the tick that finds
  // no fresh command is answered with zeros only after the grace of wall-clock time.
  constexpr std::int64_t kMs = 1'000'000;
  FakeBoard board;
  frame::HealthStats health("robot_server");
  RobotServerConfig c = config(true);
  c.idle_answer_grace_ns = 30 * kMs;
  RobotServer server(c, board, health);
  server.onTick(tick(0), 1000 * kMs);
  EXPECT_TRUE(board.cycles.empty()) << "no answer before the grace";
  ASSERT_TRUE(server.pollDeadline().has_value());
  EXPECT_EQ(*server.pollDeadline(), 1030 * kMs);
  EXPECT_FALSE(server.poll(1029 * kMs).cycled);
  // The command for the tick arrives within the grace: its cycle is the answer, no zero cycle.
  EXPECT_TRUE(server.onDriveCommand(command(0, 0.5, 0.0, 0.0), 0).cycled);
  EXPECT_FALSE(server.pollDeadline().has_value());
  EXPECT_FALSE(server.poll(2000 * kMs).cycled);
  ASSERT_EQ(board.cycles.size(), 1u);
  EXPECT_GT(board.cycles[0].wheels.cwiseAbs().maxCoeff(), 0.0);
  // Tactics goes silent: a stale tick (120 ms after the command) is answered with zeros once
  // its grace has passed, and only once.
  server.onTick(tick(6 * kTick), 3000 * kMs);
  EXPECT_EQ(board.cycles.size(), 1u);
  EXPECT_TRUE(server.poll(3030 * kMs).cycled);
  EXPECT_FALSE(server.poll(3100 * kMs).cycled);
  ASSERT_EQ(board.cycles.size(), 2u);
  EXPECT_EQ(board.cycles[1].wheels, Eigen::Vector3d::Zero());
}

TEST_F(RobotServerTest, LockstepDeadlineSendsZerosAfterTheTimeoutAndResumes) {
  server.onDriveCommand(command(0, 0.5, 0.0, 0.0), 0);
  for (std::int64_t t = kTick; t <= 5 * kTick; t += kTick) {
    server.onTick(tick(t));  // tactics silent, but within 100 ms: nothing to do
  }
  EXPECT_EQ(board.cycles.size(), 1u);
  EXPECT_EQ(counter(kDriveTimeouts), 0u);
  server.onTick(tick(6 * kTick));  // 120 ms after the last command
  server.onTick(tick(7 * kTick));
  ASSERT_EQ(board.cycles.size(), 3u);
  EXPECT_EQ(board.cycles[1].now_ns, 6 * kTick);
  EXPECT_EQ(board.cycles[1].wheels, Eigen::Vector3d::Zero());
  EXPECT_EQ(board.cycles[2].now_ns, 7 * kTick);
  EXPECT_EQ(board.cycles[2].wheels, Eigen::Vector3d::Zero());
  EXPECT_EQ(counter(kDriveTimeouts), 1u);
  // A new command: it drives again, and the ticks go quiet.
  server.onDriveCommand(command(8 * kTick, 0.5, 0.0, 0.0), 0);
  server.onTick(tick(9 * kTick));
  ASSERT_EQ(board.cycles.size(), 4u);
  EXPECT_EQ(board.cycles[3].now_ns, 8 * kTick);
  expectWheels(board.cycles[3].wheels, core::inverseKinematicsRobot(core::RobotGeometry::fieldPlayer(),
                                                                    Eigen::Vector3d(0.5, 0.0, 0.0)));
}

TEST_F(RealtimeRobotServerTest, TimerDeadlineSendsZerosAfterTheTimeoutAndResumes) {
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(core::RobotGeometry::fieldPlayer(),
                                                              Eigen::Vector3d(0.0, 0.4, 1.0));
  // The stamp is of another clock; the deadline starts at receipt (now_ns).
  const auto out = server.onDriveCommand(command(123, 0.0, 0.4, 1.0), 1000 * kMs);
  EXPECT_TRUE(out.accepted);
  EXPECT_FALSE(out.cycled) << "realtime: the 50 Hz loop runs the cycles";
  EXPECT_TRUE(board.cycles.empty());
  for (std::int64_t t = 1000 * kMs; t <= 1100 * kMs; t += kTick) server.onTimer(t);
  ASSERT_EQ(board.cycles.size(), 6u);
  for (const auto& c : board.cycles) expectWheels(c.wheels, wheels);
  server.onTimer(1120 * kMs);
  EXPECT_EQ(board.cycles.back().wheels, Eigen::Vector3d::Zero());
  EXPECT_EQ(counter(kDriveTimeouts), 1u);
  server.onDriveCommand(command(124, 0.0, 0.4, 1.0), 1130 * kMs);
  server.onTimer(1140 * kMs);
  expectWheels(board.cycles.back().wheels, wheels);
}

TEST_F(RealtimeRobotServerTest, InvalidCommandKeepsThePreviousOne) {
  server.onDriveCommand(command(1, 0.3, 0.0, 0.0), 0);
  server.onDriveCommand(command(2, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), 10 * kMs);
  server.onTimer(20 * kMs);
  ASSERT_EQ(board.cycles.size(), 1u);
  EXPECT_GT(board.cycles[0].wheels.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_TRUE(board.cycles[0].wheels.allFinite());
  EXPECT_EQ(counter(frame::kInvalidMessages), 1u);
}

TEST_F(RealtimeRobotServerTest, KickGoesToTheBoardOnce) {
  server.onDriveCommand(command(1, 0.2, 0.0, 0.0, 64), 0);
  server.onTimer(kTick);
  server.onTimer(2 * kTick);
  ASSERT_EQ(board.cycles.size(), 2u);
  EXPECT_EQ(board.cycles[0].kick, 64);
  EXPECT_EQ(board.cycles[1].kick, 0) << "the same command again: no second kick";
  EXPECT_GT(board.cycles[1].wheels.cwiseAbs().maxCoeff(), 0.0);
}

TEST_F(RobotServerTest, KickStrengthIsForwarded) {
  server.onDriveCommand(command(0, 0.0, 0.0, 0.0, 1), 0);
  server.onDriveCommand(command(kTick, 0.0, 0.0, 0.0, 128), 0);
  server.onDriveCommand(command(2 * kTick, 0.0, 0.0, 0.0, 0), 0);
  ASSERT_EQ(board.cycles.size(), 3u);
  EXPECT_EQ(board.cycles[0].kick, 1);
  EXPECT_EQ(board.cycles[1].kick, 128);
  EXPECT_EQ(board.cycles[2].kick, 0);
}

TEST_F(RobotServerTest, StatusOncePerSecondOfMessageTime) {
  std::vector<msg::RobotStatus> statuses;
  board.board_health.battery_voltage = 24.5;
  board.board_health.kicker_ready = true;
  board.board_health.motor_temperatures = std::array<double, 3>{31.0, 32.0, 33.0};
  board.board_health.error_flags = 0x10002u;
  for (std::int64_t t = 0; t < 3000 * kMs; t += kTick) {
    const auto out = server.onDriveCommand(command(t, 0.1, 0.0, 0.0), 0);
    if (out.status) statuses.push_back(*out.status);
  }
  ASSERT_EQ(statuses.size(), 3u);
  EXPECT_EQ(statuses[0].stamp_ns(), 0);
  EXPECT_EQ(statuses[1].stamp_ns(), 1000 * kMs);
  EXPECT_EQ(statuses[2].stamp_ns(), 2000 * kMs);
  EXPECT_EQ(statuses[0].robot(), kRobot);
  EXPECT_DOUBLE_EQ(statuses[0].battery_voltage(), 24.5);
  EXPECT_TRUE(statuses[0].kicker_ready());
  EXPECT_EQ(statuses[0].board_error_flags(), 0x10002u);
  EXPECT_DOUBLE_EQ(statuses[0].motor_temperatures()[2], 33.0);
}

TEST_F(RobotServerTest, OdometryFromTheBoardsFeedback) {
  BoardFeedback f;
  f.lines = 1;
  f.wheel_speeds = {0.4, -0.2, 0.1};
  f.increment = core::Pose2{0.01, 0.002, 0.003};
  f.interval_ns = kTick;
  f.measured_at_ns = 7 * kTick;
  board.queueFeedback(f);
  const auto first = server.onDriveCommand(command(7 * kTick, 0.1, 0.0, 0.0), 0);
  ASSERT_TRUE(first.odometry.has_value());
  const msg::Odometry& o = *first.odometry;
  EXPECT_EQ(o.robot(), kRobot);
  EXPECT_EQ(o.seq(), 0u);
  EXPECT_EQ(o.stamp_ns(), 7 * kTick);
  EXPECT_EQ(o.interval_ns(), kTick);
  EXPECT_DOUBLE_EQ(o.wheel_speeds()[0], 0.4);
  EXPECT_DOUBLE_EQ(o.wheel_speeds()[1], -0.2);
  EXPECT_DOUBLE_EQ(o.increment().x(), 0.01);
  EXPECT_DOUBLE_EQ(o.increment().theta(), 0.003);
  // No feedback: no odometry. Feedback arriving between cycles: odometry from service().
  EXPECT_FALSE(server.onDriveCommand(command(8 * kTick, 0.1, 0.0, 0.0), 0).odometry);
  f.measured_at_ns = 8 * kTick;
  board.queueFeedback(f);
  const auto later = server.service(8 * kTick);
  ASSERT_TRUE(later.odometry.has_value());
  EXPECT_EQ(later.odometry->seq(), 1u);
  EXPECT_EQ(later.odometry->stamp_ns(), 8 * kTick);
}

TEST_F(RobotServerTest, BoardFaultBecomesAHealthErrorOnce) {
  server.onDriveCommand(command(0, 0.1, 0.0, 0.0), 0);
  EXPECT_FALSE(health.snapshot(0).last_error.has_value());
  board.board_health.running = false;
  board.board_health.last_error = "connection lost: 21 commands in a row without an answer";
  board.board_health.reinits = 1;
  const auto out = server.onDriveCommand(command(kTick, 0.1, 0.0, 0.0), 0);
  ASSERT_TRUE(out.board_error.has_value());
  const frame::HealthSnapshot s = health.snapshot(0);
  ASSERT_TRUE(s.last_error.has_value());
  EXPECT_NE(s.last_error->message.find("connection lost"), std::string::npos);
  EXPECT_EQ(s.last_error->time_ns, kTick);
  EXPECT_EQ(s.error_count, 1u);
  EXPECT_EQ(counter(kBoardReinits), 1u);
  // The same problem again is not a new error; the server keeps cycling.
  EXPECT_FALSE(server.onDriveCommand(command(2 * kTick, 0.1, 0.0, 0.0), 0).board_error);
  EXPECT_EQ(health.snapshot(0).error_count, 1u);
  EXPECT_EQ(board.cycles.size(), 3u);
}

TEST_F(RobotServerTest, NegativeTickTimeIsInvalid) {
  EXPECT_FALSE(server.onTick(tick(-kTick)).accepted);
  EXPECT_TRUE(board.cycles.empty());
  EXPECT_EQ(counter(frame::kInvalidMessages), 1u);
}

TEST(DrivePipeline, NonFiniteVelocityGivesZeroWheels) {
  const WheelSetpoints s = wheelSetpoints(core::RobotGeometry::fieldPlayer(),
                                          core::MotionPriority::kTranslation,
                                          Eigen::Vector3d(std::nan(""), 0.0, 0.0));
  EXPECT_EQ(s.wheels, Eigen::Vector3d::Zero());
  EXPECT_TRUE(s.saturated);
}

TEST(DrivePipeline, GoalkeeperBaseUsesItsWheelDistance) {
  const core::RobotGeometry g = core::RobotGeometry::goalkeeper();
  const WheelSetpoints s =
      wheelSetpoints(g, core::MotionPriority::kTranslation, Eigen::Vector3d(0.0, 0.0, 2.0));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.wheels(i), 0.21 * 2.0, 1e-12);
}

}  // namespace
}  // namespace omni::robot_server

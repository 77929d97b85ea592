// LockstepGate: waits for every robot, releases on timeout and counts it, ignores duplicates,
// stale, early and unknown commands, withholds invalid ones; with FieldSimulation behind it.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "field_sim/field_simulation.hpp"
#include "field_sim/lockstep_gate.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

constexpr RobotKey kA{0, 1}, kB{0, 2}, kC{1, 1};

RobotCommand cmd(RobotKey key, std::uint64_t tick, double vx = 0.5) {
  return test::drive(key, tick, vx, 0.0, 0.0);
}

TEST(LockstepGate, WaitsForEveryRobot) {
  LockstepGate gate({kA, kB, kC}, 50.0);
  EXPECT_EQ(gate.offer(cmd(kA, 0)), CommandStatus::kAccepted);
  EXPECT_EQ(gate.offer(cmd(kC, 0)), CommandStatus::kAccepted);
  EXPECT_FALSE(gate.complete());
  EXPECT_FALSE(gate.ready(49.9));
  EXPECT_FALSE(gate.tryRelease(10.0).has_value());
  EXPECT_EQ(gate.missing(), std::vector<RobotKey>{kB});
  EXPECT_EQ(gate.offer(cmd(kB, 0)), CommandStatus::kAccepted);
  ASSERT_TRUE(gate.ready(0.0));
  const auto release = gate.tryRelease(0.0);
  ASSERT_TRUE(release.has_value());
  EXPECT_EQ(release->tick, 0u);
  EXPECT_FALSE(release->timed_out);
  EXPECT_TRUE(release->missing.empty());
  EXPECT_EQ(release->commands.size(), 3u);
  EXPECT_EQ(gate.tick(), 1u);
  EXPECT_FALSE(gate.complete());  // the next tick starts empty
  EXPECT_EQ(gate.counters().timeouts, 0u);
  EXPECT_EQ(gate.counters().releases, 1u);
}

TEST(LockstepGate, ReleasesOnTimeoutAndCountsIt) {
  LockstepGate gate({kA, kB, kC}, 50.0);
  gate.offer(cmd(kB, 0));
  EXPECT_FALSE(gate.tryRelease(std::numeric_limits<double>::quiet_NaN()).has_value());
  const auto release = gate.tryRelease(50.0);
  ASSERT_TRUE(release.has_value());
  EXPECT_TRUE(release->timed_out);
  EXPECT_EQ(release->missing, (std::vector<RobotKey>{kA, kC}));
  ASSERT_EQ(release->commands.size(), 1u);
  EXPECT_EQ(release->commands[0].robot, kB);
  // A second timeout.
  EXPECT_TRUE(gate.tryRelease(1000.0)->timed_out);
  EXPECT_EQ(gate.counters().timeouts, 2u);
  EXPECT_EQ(gate.counters().missed_answers, 5u);
}

TEST(LockstepGate, IgnoresDuplicateStaleEarlyAndUnknownCommands) {
  LockstepGate gate({kA, kB}, 50.0, {}, 10);
  EXPECT_EQ(gate.offer(cmd(kA, 10, 0.5)), CommandStatus::kAccepted);
  EXPECT_EQ(gate.offer(cmd(kA, 10, 0.9)), CommandStatus::kDuplicate);
  EXPECT_EQ(gate.offer(cmd(kB, 9)), CommandStatus::kStale);
  EXPECT_EQ(gate.offer(cmd(kB, 11)), CommandStatus::kEarly);
  EXPECT_EQ(gate.offer(cmd({1, 7}, 10)), CommandStatus::kUnknownRobot);
  EXPECT_FALSE(gate.complete());  // none of those answered for B
  EXPECT_EQ(gate.offer(cmd(kB, 10)), CommandStatus::kAccepted);
  const auto release = gate.tryRelease(0.0);
  ASSERT_TRUE(release.has_value());
  EXPECT_DOUBLE_EQ(release->commands[0].vx, 0.5);  // the first answer counts
  // The late copy of tick 10 is stale now.
  EXPECT_EQ(gate.offer(cmd(kA, 10)), CommandStatus::kStale);
  const CommandCounters& n = gate.counters().commands;
  EXPECT_EQ(n.accepted, 2u);
  EXPECT_EQ(n.duplicate, 1u);
  EXPECT_EQ(n.stale, 2u);
  EXPECT_EQ(n.early, 1u);
  EXPECT_EQ(n.unknown_robot, 1u);
}

TEST(LockstepGate, InvalidCommandAnswersButIsWithheld) {
  LockstepGate gate({kA, kB}, 50.0);
  RobotCommand bad = cmd(kA, 0);
  bad.omega = std::nan("");
  EXPECT_EQ(gate.offer(bad), CommandStatus::kInvalid);
  EXPECT_EQ(gate.offer(cmd(kA, 0)), CommandStatus::kDuplicate);
  gate.offer(cmd(kB, 0));
  const auto release = gate.tryRelease(0.0);
  ASSERT_TRUE(release.has_value());
  EXPECT_FALSE(release->timed_out);
  ASSERT_EQ(release->commands.size(), 1u);
  EXPECT_EQ(release->commands[0].robot, kB);
  EXPECT_EQ(gate.counters().commands.invalid, 1u);
}

TEST(LockstepGate, RejectsBadConstruction) {
  EXPECT_THROW(LockstepGate({kA, kA}, 50.0), std::invalid_argument);
  EXPECT_THROW(LockstepGate({kA}, 0.0), std::invalid_argument);
  EXPECT_THROW(LockstepGate({kA}, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(LockstepGate, DrivesTheSimulationTickByTick) {
  FieldSimulation sim(test::quietConfig({test::robotAt(0, 1, 0.0, 0.0, 0.0),
                                         test::robotAt(0, 2, 0.0, 2.0, 0.0)}));
  LockstepGate gate(sim.robotKeys(), 50.0);
  for (int k = 0; k < 20; ++k) {
    ASSERT_EQ(gate.tick(), sim.tick());
    gate.offer(cmd(kA, gate.tick(), 1.0));
    if (k < 3) gate.offer(cmd(kB, gate.tick(), 1.0));  // B falls silent after tick 2
    auto release = gate.tryRelease(k < 3 ? 0.0 : 50.0);
    ASSERT_TRUE(release.has_value());
    const TickResult& r = sim.step(release->commands);
    EXPECT_EQ(r.robots[0].source, CommandSource::kFresh);
    const CommandSource expected =
        k < 3 ? CommandSource::kFresh : (k < 7 ? CommandSource::kHeld : CommandSource::kStopped);
    EXPECT_EQ(r.robots[1].source, expected) << "tick " << k;
  }
  EXPECT_EQ(gate.counters().timeouts, 17u);
  EXPECT_EQ(sim.latest().commands.accepted, 20u + 3u);
}

}  // namespace
}  // namespace omni::field_sim

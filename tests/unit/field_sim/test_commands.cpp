// Commands given straight to FieldSimulation::step(): invalid ones are counted and never
// applied, stale/early/duplicate/unknown ones are counted and ignored.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "field_sim/field_simulation.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

constexpr RobotKey kRobot{0, 1};

TEST(CommandValidity, LimitsAndFiniteness) {
  const CommandLimits limits;
  auto valid = [&](double vx, double vy, double w, int kick) {
    return commandValid(test::drive(kRobot, 0, vx, vy, w, kick), limits);
  };
  EXPECT_TRUE(valid(3.0, 4.0, 20.0, 128));  // |v| = 5 exactly, |ω| = 20, kick 128: in range
  EXPECT_TRUE(valid(0.0, 0.0, -20.0, 0));
  EXPECT_FALSE(valid(3.0, 4.01, 0.0, 0));
  EXPECT_FALSE(valid(0.0, 0.0, 20.01, 0));
  EXPECT_FALSE(valid(0.0, 0.0, 0.0, 129));
  EXPECT_FALSE(valid(0.0, 0.0, 0.0, -1));
  EXPECT_FALSE(valid(std::nan(""), 0.0, 0.0, 0));
  EXPECT_FALSE(valid(0.0, std::numeric_limits<double>::infinity(), 0.0, 0));
  EXPECT_FALSE(valid(0.0, 0.0, -std::numeric_limits<double>::infinity(), 0));
}

TEST(Commands, InvalidCommandsAreCountedAndNeverApplied) {
  FieldSimulation sim(test::quietConfig({test::robotAt(0, 1, 0.0, 0.0, 0.0)}));
  sim.step({test::drive(kRobot, 0, 0.5, 0.0, 0.0)});
  const RobotCommand bad[] = {
      test::drive(kRobot, 1, std::nan(""), 0.0, 0.0),
      test::drive(kRobot, 2, 6.0, 0.0, 0.0),
      test::drive(kRobot, 3, 0.0, 0.0, 25.0),
      test::drive(kRobot, 4, 0.0, 0.0, 0.0, 129),
      test::drive(kRobot, 5, 0.0, -std::numeric_limits<double>::infinity(), 0.0),
      test::drive(kRobot, 6, 0.0, 0.0, 0.0, -3),
  };
  for (int k = 0; k < 6; ++k) {
    const TickResult& r = sim.step({bad[k]});
    EXPECT_EQ(r.commands.invalid, static_cast<std::uint64_t>(k + 1));
    // The last valid command (0.5 m/s, tick 0) is held for 100 ms, then the robot stops.
    const RobotTruth& robot = r.robots[0];
    if (k + 1 < 5) {
      EXPECT_EQ(robot.source, CommandSource::kHeld) << k;
      EXPECT_EQ(robot.command, Eigen::Vector3d(0.5, 0.0, 0.0)) << k;
    } else {
      EXPECT_EQ(robot.source, CommandSource::kStopped) << k;
      EXPECT_EQ(robot.command, Eigen::Vector3d::Zero()) << k;
    }
    EXPECT_TRUE(robot.wheel_commanded.allFinite());
    EXPECT_TRUE(robot.pose.position().allFinite());
    EXPECT_LE(robot.wheel_commanded.cwiseAbs().maxCoeff(), 1.9);
  }
  EXPECT_EQ(sim.latest().commands.accepted, 1u);
  const auto& events = sim.latest().events;
  EXPECT_TRUE(std::none_of(events.begin(), events.end(),
                           [](const FieldEvent& e) { return e.kind == EventKind::kKick; }));
}

TEST(Commands, StaleEarlyDuplicateAndUnknownAreIgnored) {
  FieldSimulation sim(test::quietConfig({test::robotAt(0, 1, 0.0, 0.0, 0.0)}));
  test::runIdle(sim, 5);
  const TickResult& r = sim.step({
      test::drive(kRobot, 4, 2.0, 0.0, 0.0),   // stale
      test::drive(kRobot, 6, 2.0, 0.0, 0.0),   // early
      test::drive({1, 1}, 5, 2.0, 0.0, 0.0),   // unknown robot
      test::drive(kRobot, 5, 0.3, 0.0, 0.0),   // the answer
      test::drive(kRobot, 5, 2.0, 0.0, 0.0),   // duplicate
  });
  EXPECT_EQ(r.commands.stale, 1u);
  EXPECT_EQ(r.commands.early, 1u);
  EXPECT_EQ(r.commands.unknown_robot, 1u);
  EXPECT_EQ(r.commands.duplicate, 1u);
  EXPECT_EQ(r.commands.accepted, 1u);
  EXPECT_EQ(r.robots[0].command, Eigen::Vector3d(0.3, 0.0, 0.0));
}

}  // namespace
}  // namespace omni::field_sim

// Robot motion through FieldSimulation, for both plants: steady commands are reached, wheel
// limits hold, rotation stays in place, and the dynamic plant's forward step response is
// compared with the identified model (3.19).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/kinematics/three_wheel.hpp"
#include "field_sim/field_simulation.hpp"
#include "field_sim/motor_plant.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

using test::quietConfig;
using test::robotAt;

constexpr RobotKey kRobot{0, 1};

class PlantTest : public ::testing::TestWithParam<PlantKind> {
 protected:
  FieldSimConfig config(double x, double y, double theta) const {
    FieldSimConfig c = quietConfig({robotAt(0, 1, x, y, theta)});
    c.plant.kind = GetParam();
    return c;
  }
};

TEST_P(PlantTest, StraightCommandReachesItsSpeedAndDistance) {
  const double heading = 0.3;
  FieldSimulation sim(config(-4.0, -1.0, heading));
  const double seconds = 3.0;
  const TickResult& r = test::runConstant(sim, {kRobot}, 1.0, 0.0, 0.0,
                                          static_cast<int>(seconds / 0.02));
  const RobotTruth& robot = r.robots[0];
  // Steady state: 1 m/s forward (the identified x channel has DC gain 1.012).
  EXPECT_NEAR(robot.velocity.x(), 1.0, 0.015);
  EXPECT_NEAR(robot.velocity.y(), 0.0, 1e-3);
  EXPECT_NEAR(robot.velocity.z(), 0.0, 1e-3);
  // Distance: the command time minus the actuator lag; both plants lag about 1/6.9 s, so the
  // robot ends between 0.05 and 0.25 m short of 3 m, along its heading.
  const Vec2 moved = robot.pose.position() - Vec2(-4.0, -1.0);
  const Vec2 along = core::unitVector(heading);
  const double forward = moved.dot(along);
  EXPECT_GT(forward, seconds - 0.25);
  EXPECT_LT(forward, seconds - 0.05);
  EXPECT_NEAR(moved.x() * along.y() - moved.y() * along.x(), 0.0, 1e-3);  // no lateral drift
  EXPECT_NEAR(robot.pose.theta, heading, 1e-3);
}

TEST_P(PlantTest, PureRotationTurnsInPlace) {
  FieldSimulation sim(config(1.0, 2.0, 0.0));
  const double omega = 2.0;
  test::runConstant(sim, {kRobot}, 0.0, 0.0, omega, 100);  // 2 s to settle
  const double theta_before = sim.latest().robots[0].pose.theta;
  const TickResult& r = test::runConstant(sim, {kRobot}, 0.0, 0.0, omega, 50);  // 1 s more
  const RobotTruth& robot = r.robots[0];
  EXPECT_NEAR(robot.velocity.z(), omega, 0.02 * omega);
  EXPECT_NEAR(core::angleDiff(robot.pose.theta, theta_before), core::wrapAngle(omega * 1.0), 0.05);
  EXPECT_LT((robot.pose.position() - Vec2(1.0, 2.0)).norm(), 0.01);
  // All three wheels turn alike: q̇_i = L_w ω.
  const double expected = core::RobotGeometry::fieldPlayer().wheel_distance * omega;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(robot.wheel_actual(i), expected, 0.02 * expected);
}

TEST_P(PlantTest, CommandedWheelSpeedsNeverExceedTheLimit) {
  FieldSimulation sim(config(0.0, 0.0, 0.0));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(-4.0, 4.0);
  std::uniform_real_distribution<double> turn(-15.0, 15.0);
  const double limit = core::RobotGeometry::fieldPlayer().max_wheel_speed;
  double max_commanded = 0.0;
  double max_actual = 0.0;
  double max_settled = 0.0;
  for (int block = 0; block < 60; ++block) {
    const double vx = speed(rng), vy = speed(rng), w = turn(rng);
    for (int k = 0; k < 25; ++k) {  // each random command held for 0.5 s
      const TickResult& r = sim.step({test::drive(kRobot, sim.tick(), vx, vy, w)});
      max_commanded = std::max(max_commanded, r.robots[0].wheel_commanded.cwiseAbs().maxCoeff());
      max_actual = std::max(max_actual, r.robots[0].wheel_actual.cwiseAbs().maxCoeff());
    }
    max_settled = std::max(max_settled, sim.latest().robots[0].wheel_actual.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(max_commanded, limit);
  EXPECT_GT(max_commanded, 0.99 * limit);  // the commands did saturate
  // Actual wheel speeds are the plant's business: the identified model overshoots (ω by
  // ≈ 27 %), and in the dynamic plant the other wheels can drag one past its motor's no-load
  // speed through the rigid body (that motor then brakes). Recorded, not asserted.
  RecordProperty("max_actual_wheel_speed", std::to_string(max_actual));
  RecordProperty("max_settled_wheel_speed", std::to_string(max_settled));
}

INSTANTIATE_TEST_SUITE_P(BothPlants, PlantTest,
                         ::testing::Values(PlantKind::kDynamic, PlantKind::kIdentified),
                         [](const auto& info) {
                           return info.param == PlantKind::kDynamic ? std::string("Dynamic")
                                                                    : std::string("Identified");
                         });

// Step response of one robot-frame channel through the simulation.
std::vector<double> stepResponse(PlantKind kind, const Eigen::Vector3d& command, int channel,
                                 int ticks) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
  c.plant.kind = kind;
  FieldSimulation sim(c);
  std::vector<double> out;
  for (int k = 0; k < ticks; ++k) {
    const TickResult& r =
        sim.step({test::drive(kRobot, sim.tick(), command.x(), command.y(), command.z())});
    out.push_back(r.robots[0].velocity(channel));
  }
  return out;
}

TEST(DynamicPlant, ForwardStepMatchesTheIdentifiedModel) {
  // 1.5 s of a 1 m/s forward step, sampled every tick: the dynamic plant is tuned to the
  // identified x channel (3.19); lateral and rotational responses are only reported.
  const int ticks = 75;
  struct Channel {
    const char* name;
    Eigen::Vector3d command;
    int index;
  };
  const Channel channels[] = {{"x", {1.0, 0.0, 0.0}, 0}, {"y", {0.0, 1.0, 0.0}, 1},
                              {"omega", {0.0, 0.0, 2.0}, 2}};
  for (const Channel& ch : channels) {
    const auto dyn = stepResponse(PlantKind::kDynamic, ch.command, ch.index, ticks);
    const auto idn = stepResponse(PlantKind::kIdentified, ch.command, ch.index, ticks);
    double worst = 0.0;
    for (int k = 0; k < ticks; ++k) worst = std::max(worst, std::abs(dyn[k] - idn[k]));
    const double relative = worst / ch.command(ch.index);
    RecordProperty(std::string("max_relative_mismatch_") + ch.name, std::to_string(relative));
    if (ch.index == 0) {
      EXPECT_LT(relative, 0.03);
    }
    // Whatever the transient, both settle on the command (identified DC gains 0.99–1.012).
    EXPECT_NEAR(dyn.back(), ch.command(ch.index), 0.02 * ch.command(ch.index)) << ch.name;
    EXPECT_NEAR(idn.back(), ch.command(ch.index), 0.02 * ch.command(ch.index)) << ch.name;
  }
}

TEST(DynamicPlant, ForwardStepRisesWithTheTranslationPole) {
  // 1 − e^{−1} of the step is reached after one time constant 1/p1 = 1/6.897 s ≈ 0.145 s.
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
  c.plant.substeps_per_tick = 50;  // 0.4 ms substeps to resolve the crossing finely
  c.tick_s = 0.002;
  FieldSimulation sim(c);
  double crossing = -1.0;
  for (int k = 0; k < 500 && crossing < 0.0; ++k) {
    const TickResult& r = sim.step({test::drive(kRobot, sim.tick(), 1.0, 0.0, 0.0)});
    if (r.robots[0].velocity.x() >= 1.0 - std::exp(-1.0)) crossing = r.time;
  }
  EXPECT_NEAR(crossing, 1.0 / 6.897, 0.01);
}

TEST(DynamicPlant, GainsFollowThePolePlacement) {
  const auto g = core::RobotGeometry::fieldPlayer();
  const auto p = core::DynamicParameters::attemptoDefaults();
  const MotorGains a = motorGainsForPoles(g, p, 6.897, 30.0);
  EXPECT_NEAR(a.setpoint_weight, 6.897 / 36.897, 1e-12);
  // Doubling both poles doubles kp and quadruples ki; b is scale-free.
  const MotorGains b = motorGainsForPoles(g, p, 2 * 6.897, 60.0);
  EXPECT_NEAR(b.kp / a.kp, 2.0, 1e-12);
  EXPECT_NEAR(b.ki / a.ki, 4.0, 1e-12);
  EXPECT_NEAR(b.setpoint_weight, a.setpoint_weight, 1e-12);
  EXPECT_THROW(motorGainsForPoles(g, p, 0.0, 30.0), std::invalid_argument);
}

TEST(CommandHold, RobotWithoutCommandsStopsAfterHundredMilliseconds) {
  FieldSimulation sim(quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)}));
  sim.step({test::drive(kRobot, 0, 1.0, 0.0, 0.0)});
  EXPECT_EQ(sim.latest().robots[0].source, CommandSource::kFresh);
  // Ticks 1..4 (20–100 ms after the command's tick began) keep it ...
  for (int k = 1; k <= 4; ++k) {
    const TickResult& r = sim.step({});
    EXPECT_EQ(r.robots[0].source, CommandSource::kHeld) << "tick " << k;
    EXPECT_DOUBLE_EQ(r.robots[0].command.x(), 1.0);
  }
  // ... from 100 ms on the robot is commanded to stand still.
  for (int k = 5; k <= 60; ++k) {
    const TickResult& r = sim.step({});
    EXPECT_EQ(r.robots[0].source, CommandSource::kStopped) << "tick " << k;
    EXPECT_EQ(r.robots[0].wheel_commanded, Eigen::Vector3d::Zero());
  }
  EXPECT_LT(sim.latest().robots[0].velocity.norm(), 0.01);
}

TEST(CommandHold, NeverCommandedRobotStaysAtRest) {
  FieldSimulation sim(quietConfig({robotAt(1, 3, 2.0, 1.0, 0.5)}));
  const TickResult& r = test::runIdle(sim, 25);
  EXPECT_EQ(r.robots[0].source, CommandSource::kStopped);
  EXPECT_EQ(r.robots[0].pose.position(), Vec2(2.0, 1.0));
}

TEST(Goalkeeper, UsesTheWiderWheelBase) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0, true)});
  FieldSimulation sim(c);
  const TickResult& r = test::runConstant(sim, {kRobot}, 0.0, 0.0, 1.0, 1);
  const double expected = core::RobotGeometry::goalkeeper().wheel_distance * 1.0;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.robots[0].wheel_commanded(i), expected, 1e-12);
}

}  // namespace
}  // namespace omni::field_sim

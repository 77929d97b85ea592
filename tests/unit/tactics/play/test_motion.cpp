// Motion: the go-to controller reaches a pose, every command stays within the wheel limit
// for random (also non-finite) requests, the ramps bound the change per cycle, and STOP
// brakes to zero within 1 s.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/kinematics/actuator.hpp"
#include "play_fixtures.hpp"
#include "tactics/play/motion.hpp"

namespace omni::tactics::play {
namespace {

using testing::kTick;

bool inLimit(const MotionCommand& c, const core::RobotGeometry& g) {
  return c.velocity.allFinite() &&
         core::wheelsWithinLimit(core::inverseKinematicsRobot(g, c.velocity), g.max_wheel_speed,
                                 1e-9);
}

TEST(Motion, GoToReachesThePoseOnTheRobotModel) {
  const PlayParams p = testing::params(0, 2);
  Motion m(p);
  RobotPlant robot({0.0, 0.0, 0.0});
  core::Pose2 last = robot.pose();
  for (int k = 0; k < 400; ++k) {
    const core::Pose2 pose = robot.pose();
    const double omega = k == 0 ? 0.0 : core::angleDiff(pose.theta, last.theta) / 0.02;
    last = pose;
    const MotionCommand c = m.goTo(pose, omega, {3.0, -2.0}, 1.5, p.max_speed, 0.02);
    ASSERT_TRUE(inLimit(c, p.geometry));
    m.commit(c);
    robot.drive(testing::driveOf(c.velocity));
  }
  EXPECT_NEAR(robot.pose().x, 3.0, 0.05);
  EXPECT_NEAR(robot.pose().y, -2.0, 0.05);
  EXPECT_NEAR(core::angleDiff(robot.pose().theta, 1.5), 0.0, 0.05);
}

TEST(Motion, RandomRequestsStayWithinTheWheelLimitAndTheRamps) {
  const PlayParams p = testing::params(1, 3);
  Motion m(p);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 5000; ++k) {
    const core::Pose2 pose{u(rng), u(rng), u(rng)};
    Vec2 v(u(rng), u(rng));
    double w = u(rng);
    if (pick(rng) == 0) v.x() = nan;
    if (pick(rng) == 0) w = inf;
    const Vec2 before = m.lastVelocity();
    const double before_w = m.lastOmega();
    const MotionCommand c = k % 3 == 0 ? m.goTo(pose, u(rng), {u(rng), u(rng)}, u(rng), 5.0, 0.02)
                                       : m.command(pose, v, w, p.max_acceleration, 0.02);
    ASSERT_TRUE(inLimit(c, p.geometry)) << k;
    EXPECT_LE((c.world - before).norm(), p.max_acceleration * 0.02 + 1e-9) << k;
    EXPECT_LE(std::abs(c.velocity.z() - before_w), p.max_angular_acceleration * 0.02 + 1e-9) << k;
    m.commit(c);
  }
}

TEST(Motion, TheFieldFenceStopsTheRobotBeforeItIsFarOutside) {
  const PlayParams p = testing::params(0, 2);
  const FieldDims field;
  // Far inside: untouched. Near the end line: the outward speed shrinks to 0 at 0.25 m out.
  EXPECT_EQ(fenced(field, {0.0, 0.0}, {2.0, -2.0}, 2.0), Vec2(2.0, -2.0));
  EXPECT_NEAR(fenced(field, {9.0, 0.0}, {2.0, 1.0}, 2.0).x(), std::sqrt(2.0 * kFenceBeyond), 1e-12);
  EXPECT_EQ(fenced(field, {9.0 + kFenceBeyond, 0.0}, {2.0, 1.0}, 2.0), Vec2(0.0, 1.0));
  EXPECT_EQ(fenced(field, {9.6, 0.0}, {-1.0, 0.0}, 2.0), Vec2(-1.0, 0.0));  // back in: free
  EXPECT_NEAR(fenced(field, {0.0, -6.1}, {0.0, -1.0}, 2.0).y(), -std::sqrt(2.0 * 0.15), 1e-9);
  // Closed loop: driving at a point outside the field, the robot stays within the fence (plus
  // the actuators' lag, well inside the arbiter's 0.5 m).
  Motion m(p);
  RobotPlant robot({6.0, 4.0, 0.0});
  for (int k = 0; k < 300; ++k) {
    const MotionCommand c = m.goTo(robot.pose(), 0.0, {12.0, 9.0}, 0.0, p.max_speed, 0.02);
    m.commit(c);
    robot.drive(testing::driveOf(c.velocity));
    ASSERT_LT(robot.pose().x, 9.0 + 0.4) << k;
    ASSERT_LT(robot.pose().y, 6.0 + 0.4) << k;
  }
}

TEST(Motion, StopBrakesToZeroWithinOneSecond) {
  const PlayParams p = testing::params(0, 2);
  Motion m(p);
  const core::Pose2 pose{0.0, 0.0, 0.3};
  // Full speed ahead first.
  for (int k = 0; k < 100; ++k) m.commit(m.command(pose, {2.2, 0.0}, 4.0, p.max_acceleration, 0.02));
  ASSERT_GT(m.lastVelocity().norm(), 1.5);
  double previous = m.lastVelocity().norm();
  int cycles = 0;
  while (m.lastVelocity().norm() > 0.0 || m.lastOmega() != 0.0) {
    const MotionCommand c = m.stop(pose, kTick / 1e9);
    m.commit(c);
    EXPECT_LE(c.world.norm(), previous + 1e-12);
    previous = c.world.norm();
    ASSERT_LT(++cycles, 1000);
  }
  EXPECT_LE(cycles * kTick, 1'000'000'000);
}

}  // namespace
}  // namespace omni::tactics::play

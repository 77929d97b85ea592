// Unit conversions (1024 units = 1.9 m/s), the kick strength mapping and timing, and the
// odometry increment.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "core/kinematics/three_wheel.hpp"
#include "tmc200/kicker.hpp"
#include "tmc200/odometry.hpp"
#include "tmc200/units.hpp"

namespace omni::hw::tmc200 {
namespace {

using namespace std::chrono_literals;

TEST(Tmc200Units, FullScaleIsTheThesisWheelSpeed) {
  const WheelUnits u = WheelUnits::attempto();
  // Thesis ch. 2.1: 8200 rpm, 18:1, 80 mm wheels ⇒ 1.9 m/s.
  EXPECT_NEAR(u.maxWheelSpeed(), 1.9, 0.01);
  EXPECT_NEAR(u.toMetresPerSecond(1024), 1.9, 0.01);
  EXPECT_EQ(u.toUnits(u.maxWheelSpeed()), 1024);
  EXPECT_EQ(u.toUnits(-u.maxWheelSpeed()), -1024);
  // 1.9 m/s is within rounding of full scale: 1.9/1.908 · 1024 = 1019.6.
  EXPECT_NEAR(u.toUnits(1.9), 1024, 5);
}

TEST(Tmc200Units, RoundTripIsWithinHalfAUnit) {
  const WheelUnits u = WheelUnits::attempto();
  const double lsb = u.maxWheelSpeed() / 1024.0;
  for (double v = -1.9; v <= 1.9; v += 0.0137) {
    EXPECT_NEAR(u.toMetresPerSecond(u.toUnits(v)), v, lsb / 2 + 1e-12) << v;
  }
  EXPECT_EQ(u.toUnits(0.0), 0);
}

TEST(Tmc200Units, ClipsAndNeverLetsNanThrough) {
  const WheelUnits u = WheelUnits::attempto();
  EXPECT_EQ(u.toUnits(10.0), 1024);
  EXPECT_EQ(u.toUnits(-10.0), -1024);
  EXPECT_EQ(u.toUnits(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(u.toUnits(std::numeric_limits<double>::infinity()), 1024);
}

TEST(Tmc200Units, SencoValuesFollowTheDriveTrain) {
  const WheelUnits u = WheelUnits::attempto();
  EXPECT_EQ(u.sencoPulses(), 1000);  // 2 × 500 impulses
  // One wheel revolution is 18 motor revolutions of 1000 steps: π·80 mm / 18000 = 13.96 µm.
  EXPECT_NEAR(u.distancePerStep() * 18000.0, std::numbers::pi * 0.08, 1e-12);
  EXPECT_EQ(u.sencoDistance(), 14);
  EXPECT_THROW(WheelUnits(8200, 18, 80.0, 500), std::invalid_argument);  // millimetres
  EXPECT_THROW(WheelUnits(8200, 0, 0.08, 500), std::invalid_argument);
}

TEST(Tmc200Units, CurrentAndSupplyScales) {
  EXPECT_EQ(currentLimitRaw(10000.0), 1024);
  EXPECT_EQ(currentLimitRaw(5000.0), 512);
  EXPECT_EQ(currentLimitRaw(-1.0), 0);
  EXPECT_DOUBLE_EQ(currentToAmpere(512, 10.0), 5.0);
  EXPECT_DOUBLE_EQ(supplyTicksToVolt(23 * 20, 23.0, 1.5), 21.5);
  for (double v : {12.0, 21.5, 24.0, 25.5}) {
    EXPECT_NEAR(supplyTicksToVolt(voltToSupplyTicks(v, 23.0, 1.5), 23.0, 1.5), v, 0.5 / 23.0 + 1e-12);
  }
}

TEST(Tmc200Kicker, The128StrengthsAreDistinctPulsesOrderedByImpulse) {
  const KickerConfig cfg;
  std::set<std::pair<int, bool>> seen;
  double previous = 0.0;
  for (int s = 1; s <= kKickStrengths; ++s) {
    const KickPulse p = kickPulse(s, cfg);
    EXPECT_GE(p.duration_code, 0);
    EXPECT_LE(p.duration_code, 63);
    EXPECT_TRUE(seen.insert({p.duration_code, p.high_level}).second) << "strength " << s;
    const double impulse = p.levelFraction() * std::chrono::duration<double>(p.duration).count();
    EXPECT_GE(impulse, previous - 1e-15) << "strength " << s << " weaker than " << s - 1;
    previous = impulse;
    EXPECT_EQ(p.port_value, p.high_level ? 3 : 1);
    EXPECT_EQ(p.duration, cfg.duration_step * (p.duration_code + 1));
  }
  EXPECT_EQ(seen.size(), 128u);
  const KickPulse weakest = kickPulse(1, cfg), strongest = kickPulse(128, cfg);
  EXPECT_FALSE(weakest.high_level);
  EXPECT_EQ(weakest.duration_code, 0);
  EXPECT_TRUE(strongest.high_level);
  EXPECT_EQ(strongest.duration_code, 63);
  EXPECT_THROW(kickPulse(0, cfg), std::invalid_argument);
  EXPECT_THROW(kickPulse(129, cfg), std::invalid_argument);
}

TEST(Tmc200Kicker, KicksAreAtLeast400MsApartAndOnePulseAtATime) {
  KickTimer timer;
  const std::chrono::nanoseconds t0 = 5s;
  ASSERT_TRUE(timer.ready(t0));
  const auto p = timer.start(64, t0);
  ASSERT_TRUE(p);
  EXPECT_TRUE(timer.pulseActive());
  EXPECT_FALSE(timer.start(10, t0 + 1ms)) << "a second pulse while one runs";
  EXPECT_FALSE(timer.endDue(t0 + p->duration - 1ns));
  EXPECT_TRUE(timer.endDue(t0 + p->duration));
  timer.end();
  EXPECT_FALSE(timer.ready(t0 + 399ms));
  EXPECT_FALSE(timer.start(10, t0 + 399ms));
  EXPECT_TRUE(timer.ready(t0 + 400ms));
  EXPECT_TRUE(timer.start(10, t0 + 400ms));
}

TEST(Tmc200Odometry, StraightMotionAndPureRotation) {
  const core::Pose2 straight = poseIncrement({1.0, 0.5, 0.0}, 0.02);
  EXPECT_NEAR(straight.x, 0.02, 1e-12);
  EXPECT_NEAR(straight.y, 0.01, 1e-12);
  EXPECT_NEAR(straight.theta, 0.0, 1e-12);
  const core::Pose2 spin = poseIncrement({0.0, 0.0, 2.0}, 0.02);
  EXPECT_NEAR(spin.x, 0.0, 1e-12);
  EXPECT_NEAR(spin.y, 0.0, 1e-12);
  EXPECT_NEAR(spin.theta, 0.04, 1e-12);
}

TEST(Tmc200Odometry, IncrementsComposeToTheExactCircle) {
  // Driving forward at v while turning at ω traces a circle of radius v/ω: after half a turn
  // the robot is 2v/ω to the left of where it started, facing backwards.
  const double v = 1.0, w = 1.0, dt = 0.02;
  const int steps = static_cast<int>(std::lround(std::numbers::pi / w / dt));
  const double exact_dt = std::numbers::pi / w / steps;
  core::Pose2 pose;
  for (int i = 0; i < steps; ++i) pose = pose.compose(poseIncrement({v, 0.0, w}, exact_dt));
  EXPECT_NEAR(pose.x, 0.0, 1e-9);
  EXPECT_NEAR(pose.y, 2.0 * v / w, 1e-9);
  EXPECT_NEAR(std::abs(pose.theta), std::numbers::pi, 1e-9);
}

TEST(Tmc200Odometry, WheelSpeedsOfAKnownMotionGiveItBack) {
  const auto g = core::RobotGeometry::fieldPlayer();
  const Eigen::Vector3d v(0.8, -0.3, 1.5);
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(g, v);
  const core::Pose2 inc = wheelOdometryIncrement(g, wheels, 1e-4);
  EXPECT_NEAR(inc.x / 1e-4, v(0), 1e-3);
  EXPECT_NEAR(inc.y / 1e-4, v(1), 1e-3);
  EXPECT_NEAR(inc.theta / 1e-4, v(2), 1e-9);
  const core::Pose2 none = poseIncrement({std::nan(""), 0.0, 0.0}, 0.02);
  EXPECT_EQ(none.x, 0.0);
  EXPECT_EQ(poseIncrement(v, -1.0).x, 0.0);
}

}  // namespace
}  // namespace omni::hw::tmc200

// Tactics: path following in closed loop on core's robot model fed with the true pose, the
// command's limits, stamps and seq, the dropped world models, the end of an open path, and
// team/intent; without DDS. test_tactics_chain.cpp closes the loop through the environment
// model as the lockstep chain does.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/paths/path_factory.hpp"
#include "robot_plant.hpp"
#include "tactics/tactics.hpp"
#include "tactics_test_support.hpp"

namespace omni::tactics {
namespace {

using test_support::kTick;
using test_support::worldAt;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TacticsParams params(const std::string& path, core::TranslationMethod method,
                     core::OrientationMode orientation = core::OrientationMode::kConstant) {
  TacticsParams p;
  p.team = 0;
  p.robot = 5;
  p.path = core::makeNamedPath(path);
  p.follower.method = method;
  p.follower.orientation = orientation;
  return p;
}

std::uint64_t counter(const frame::HealthStats& h, std::string_view name) {
  return h.snapshot(0).counter(name);
}

using Robot = RobotPlant;

struct LoopCase {
  const char* path;
  core::TranslationMethod method;
  core::OrientationMode orientation;
};

class ClosedLoop : public ::testing::TestWithParam<LoopCase> {};

TEST_P(ClosedLoop, ConvergesToThePathWithinTheWheelLimitsAndStampsEveryCommand) {
  const LoopCase c = GetParam();
  frame::HealthStats health("tactics");
  const TacticsParams p = params(c.path, c.method, c.orientation);
  Tactics tactics(p, health);
  // Start 0.5 m off the path's start, turned away from the desired orientation.
  const core::PathPoint first = p.path->at(0.0);
  Robot robot({first.position.x() + 0.3, first.position.y() - 0.4, 1.0});

  const auto geometry = core::RobotGeometry::fieldPlayer();
  std::optional<double> hint;
  double max_late_distance = 0.0;
  double max_late_orientation = 0.0;
  const std::int64_t t0 = 1'700'000'000'000'000'000;  // a realtime-like stamp base
  const int cycles = 1500;                            // 30 s
  for (int k = 0; k < cycles; ++k) {
    const std::int64_t stamp = t0 + k * kTick;
    const TacticsOutput out = tactics.step(worldAt(stamp, robot.pose()));
    ASSERT_TRUE(out.drive.has_value()) << k;
    ASSERT_FALSE(out.rejected.has_value()) << *out.rejected;
    const msg::DriveCommand& d = *out.drive;
    EXPECT_EQ(d.stamp_ns(), stamp);
    EXPECT_EQ(d.seq(), static_cast<std::uint32_t>(k + 1));
    EXPECT_EQ(d.robot(), 5);
    EXPECT_EQ(d.kick_strength(), msg::KICK_NONE);
    const Eigen::Vector3d wheels =
        core::inverseKinematicsRobot(geometry, Eigen::Vector3d(d.vx(), d.vy(), d.omega()));
    ASSERT_TRUE(core::wheelsWithinLimit(wheels, geometry.max_wheel_speed, 1e-9))
        << k << ": " << wheels.transpose();
    robot.drive(d);

    const core::PathProjection truth = p.path->project(robot.pose().position(), hint);
    hint = truth.point.s;
    // After 10 s: the start's orientation error of 1 rad decays with the PD's slow pole
    // −k1/(1 + k1 k2) ≈ −0.31 1/s (ch. 4.3) to about 0.05 rad.
    if (k >= 500) {
      max_late_distance = std::max(max_late_distance, std::abs(truth.signed_distance));
      if (c.orientation == core::OrientationMode::kConstant) {
        max_late_orientation =
            std::max(max_late_orientation, std::abs(core::angleDiff(0.0, robot.pose().theta)));
      }
    }
  }
  // The thesis' eight-path figures (ch. 4.4, DESIGN §6): distance error < 0.26 m,
  // orientation error mostly < 0.2 rad.
  EXPECT_LT(max_late_distance, 0.26);
  EXPECT_LT(max_late_orientation, 0.2);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
  EXPECT_EQ(counter(health, kUnsafeCommands), 0U);
}

INSTANTIATE_TEST_SUITE_P(
    Paths, ClosedLoop,
    ::testing::Values(LoopCase{"eight", core::TranslationMethod::kOrthogonalProjection,
                               core::OrientationMode::kConstant},
                      LoopCase{"eight", core::TranslationMethod::kVirtualVehicle,
                               core::OrientationMode::kConstant},
                      LoopCase{"eight", core::TranslationMethod::kOrthogonalProjection,
                               core::OrientationMode::kCurvature},
                      LoopCase{"circle", core::TranslationMethod::kVirtualVehicle,
                               core::OrientationMode::kCurvature},
                      LoopCase{"sinusoid", core::TranslationMethod::kOrthogonalProjection,
                               core::OrientationMode::kConstant}));

TEST(Tactics, TheFirstWorldModelStartsTheFollowerAtTheRobot) {
  frame::HealthStats health("tactics");
  auto p = params("line", core::TranslationMethod::kOrthogonalProjection);
  Tactics tactics(p, health);
  // On the line (−2, 0) → (2, 0), facing along it: full speed along +x, no sideways, no turn.
  const auto out = tactics.step(worldAt(0, {-1.0, 0.0, 0.0}));
  ASSERT_TRUE(out.drive.has_value());
  EXPECT_NEAR(out.drive->vx(), 1.0, 1e-9);
  EXPECT_NEAR(out.drive->vy(), 0.0, 1e-9);
  EXPECT_NEAR(out.drive->omega(), 0.0, 1e-9);
  EXPECT_EQ(out.drive->seq(), 1U);
  ASSERT_TRUE(out.intent.has_value());
  EXPECT_NEAR(out.intent->target().x(), -1.0, 1e-6);  // the projection of the robot
  EXPECT_NEAR(out.intent->target().y(), 0.0, 1e-9);
}

TEST(Tactics, InvalidWorldModelsAreDroppedCountedAndChangeNothing) {
  frame::HealthStats clean_health("tactics");
  frame::HealthStats health("tactics");
  const auto p = params("eight", core::TranslationMethod::kVirtualVehicle);
  Tactics clean(p, clean_health);
  Tactics tactics(p, health);
  core::Pose2 pose{0.2, -0.1, 0.3};
  std::uint64_t invalid = 0;
  for (int k = 0; k < 100; ++k) {
    const std::int64_t stamp = k * kTick;
    if (k % 10 == 3) {
      std::vector<msg::WorldModel> bad;
      auto w = worldAt(stamp, {kNaN, pose.y, pose.theta});
      bad.push_back(w);
      w = worldAt(stamp, {pose.x, pose.y, std::numeric_limits<double>::infinity()});
      bad.push_back(w);
      w = worldAt(stamp, pose);
      w.pose().covariance()[4] = kNaN;
      bad.push_back(w);
      w = worldAt(stamp, pose);
      w.ball().valid(true);
      w.ball().position().x(kNaN);
      bad.push_back(w);
      w = worldAt(stamp, pose);
      w.obstacles().resize(1);
      w.obstacles()[0].radius(-1.0);
      bad.push_back(w);
      bad.push_back(worldAt(stamp, pose, 1, 5));        // other team
      bad.push_back(worldAt(stamp, pose, 0, 4));        // other robot
      bad.push_back(worldAt(stamp - kTick, pose));      // the previous stamp again
      bad.push_back(worldAt(stamp - 5 * kTick, pose));  // going back
      for (const auto& b : bad) {
        const auto out = tactics.step(b);
        EXPECT_FALSE(out.drive.has_value());
        EXPECT_FALSE(out.intent.has_value());
        EXPECT_TRUE(out.rejected.has_value());
        ++invalid;
      }
    }
    const auto expected = clean.step(worldAt(stamp, pose));
    const auto got = tactics.step(worldAt(stamp, pose));
    ASSERT_TRUE(expected.drive && got.drive);
    EXPECT_EQ(got.drive->seq(), expected.drive->seq());
    EXPECT_EQ(got.drive->vx(), expected.drive->vx());
    EXPECT_EQ(got.drive->vy(), expected.drive->vy());
    EXPECT_EQ(got.drive->omega(), expected.drive->omega());
    EXPECT_EQ(got.intent.has_value(), expected.intent.has_value());
    // A crude plant: move by the command for one cycle.
    const core::Vec2 v = core::robotToWorldVelocity({got.drive->vx(), got.drive->vy()}, pose.theta);
    pose = {pose.x + 0.02 * v.x(), pose.y + 0.02 * v.y(),
            core::wrapAngle(pose.theta + 0.02 * got.drive->omega())};
  }
  EXPECT_EQ(counter(health, frame::kInvalidMessages), invalid);
  EXPECT_EQ(counter(clean_health, frame::kInvalidMessages), 0U);
}

TEST(Tactics, MeasuredRotationRateIsTheHeadingDifferenceOverTheStampDifference) {
  // Two followers fed the same poses, one with a gap: the PD's derivative term sees
  // ω = Δθ/Δt, so a robot turning at 1 rad/s over 20 ms and over 60 ms gets the same command.
  frame::HealthStats health("tactics");
  const auto p = params("line", core::TranslationMethod::kOrthogonalProjection);
  Tactics a(p, health);
  Tactics b(p, health);
  a.step(worldAt(0, {-1.0, 0.0, 0.0}));
  b.step(worldAt(0, {-1.0, 0.0, 0.0}));
  const auto ra = a.step(worldAt(kTick, {-1.0, 0.0, 0.002}));
  const auto rb = b.step(worldAt(3 * kTick, {-1.0, 0.0, 0.006}));
  ASSERT_TRUE(ra.drive && rb.drive);
  // ω = k1 (e + k2 (θ̇_d − θ̇)), unsaturated here; e differs by the heading, θ̇ = 0.1 rad/s
  // in both.
  const double k1 = p.follower.rotation.k1;
  const double k2 = p.follower.rotation.k2;
  EXPECT_NEAR(ra.drive->omega(), k1 * (-0.002 - k2 * 0.1), 1e-9);
  EXPECT_NEAR(rb.drive->omega(), k1 * (-0.006 - k2 * 0.1), 1e-9);
}

TEST(Tactics, TeamIntentIsPublishedAtMostTenTimesPerSecond) {
  frame::HealthStats health("tactics");
  const auto p = params("circle", core::TranslationMethod::kOrthogonalProjection);
  Tactics tactics(p, health);
  int intents = 0;
  std::int64_t last = -1;
  core::Pose2 pose{1.0, 0.0, 0.0};
  for (int k = 0; k < 200; ++k) {  // 4 s
    const auto out = tactics.step(worldAt(k * kTick, pose));
    if (!out.intent) continue;
    ++intents;
    if (last >= 0) {
      EXPECT_GE(out.intent->stamp_ns() - last, 100'000'000);
    }
    last = out.intent->stamp_ns();
    EXPECT_EQ(out.intent->robot(), 5);
    EXPECT_EQ(out.intent->role(), msg::ROLE_NONE);
    EXPECT_EQ(out.intent->intention(), msg::INTENTION_MOVE);
    // The target is the reference point: on the circle of radius 1.
    EXPECT_NEAR(std::hypot(out.intent->target().x(), out.intent->target().y()), 1.0, 1e-6);
    pose.theta = 0.01 * k;  // any motion; the intent's rate does not depend on it
  }
  EXPECT_EQ(intents, 40);
}

TEST(Tactics, TheRobotStopsAtTheEndOfAnOpenPath) {
  for (const auto method :
       {core::TranslationMethod::kOrthogonalProjection, core::TranslationMethod::kVirtualVehicle}) {
    frame::HealthStats health("tactics");
    TacticsParams p = params("line", method);
    p.follower.constant_orientation = 0.5;
    Tactics tactics(p, health);
    Robot robot({-2.0, 0.2, 0.0});
    msg::DriveCommand last;
    bool arrived_in_time = false;
    for (int k = 0; k < 1500; ++k) {  // 30 s; the 4 m line takes about 4 s at 1 m/s
      if (k == 300) arrived_in_time = tactics.arrived();
      const auto out = tactics.step(worldAt(k * kTick, robot.pose()));
      ASSERT_TRUE(out.drive.has_value());
      last = *out.drive;
      robot.drive(last);
    }
    EXPECT_TRUE(arrived_in_time);
    EXPECT_TRUE(tactics.arrived());
    EXPECT_EQ(last.vx(), 0.0);
    EXPECT_EQ(last.vy(), 0.0);
    EXPECT_NEAR(last.omega(), 0.0, 1e-3);
    // The actuator's slow pole (≈ 0.15 s, (3.19)) lets it coast about 0.15 m past the end.
    EXPECT_NEAR(robot.pose().x, 2.0, 0.25);
    EXPECT_NEAR(robot.pose().y, 0.0, 0.05);
    // The orientation is still controlled after the stop: the PD's slow pole
    // −k1/(1 + k1 k2) ≈ −0.31 1/s (ch. 4.3) has taken it to the desired 0.5 rad.
    EXPECT_NEAR(robot.pose().theta, 0.5, 0.01);
  }
}

TEST(Tactics, RejectsBadParameters) {
  frame::HealthStats health("tactics");
  auto p = params("line", core::TranslationMethod::kOrthogonalProjection);
  p.path = nullptr;
  EXPECT_THROW(Tactics(p, health), std::invalid_argument);
  p = params("line", core::TranslationMethod::kOrthogonalProjection);
  p.robot = 9;
  EXPECT_THROW(Tactics(p, health), std::invalid_argument);
  p = params("line", core::TranslationMethod::kOrthogonalProjection);
  p.follower.rotation.k2 = 0.01;  // below the stability bound
  EXPECT_THROW(Tactics(p, health), std::invalid_argument);
}

}  // namespace
}  // namespace omni::tactics

// OdometryIntegrator: exact composition of robot-frame increments, the covariance model, and
// the pose history.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "environment_model/odometry_integrator.hpp"

namespace omni::environment_model {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr std::int64_t kDt = 20'000'000;

// The robot-frame increment of a constant twist (v forward, ω) held for dt: an arc.
core::Pose2 arc(double v, double omega, double dt) {
  const double a = omega * dt;
  if (std::abs(omega) < 1e-12) return {v * dt, 0.0, 0.0};
  return {v / omega * std::sin(a), v / omega * (1.0 - std::cos(a)), a};
}

TEST(OdometryIntegrator, AKnownSequenceGivesTheExpectedPose) {
  OdometryIntegrator odo({1.0, -0.5, 0.0}, {});
  std::int64_t t = 0;
  const auto add = [&](const core::Pose2& d) { odo.integrate(d, t += kDt, kDt); };
  for (int i = 0; i < 50; ++i) add({0.02, 0.0, 0.0});       // 1 m forward along +x
  for (int i = 0; i < 50; ++i) add({0.0, 0.0, kPi / 100});  // turn left on the spot by π/2
  for (int i = 0; i < 25; ++i) add({0.0, -0.02, 0.0});      // 0.5 m sideways to the right: +x
  for (int i = 0; i < 25; ++i) add({0.04, 0.0, 0.0});       // 1 m forward: +y
  EXPECT_NEAR(odo.pose().x, 2.5, 1e-9);
  EXPECT_NEAR(odo.pose().y, 0.5, 1e-9);
  EXPECT_NEAR(odo.pose().theta, kPi / 2, 1e-9);
  EXPECT_EQ(odo.stamp(), 150 * kDt);
}

TEST(OdometryIntegrator, AFullCircleReturnsToTheStart) {
  const core::Pose2 start{-1.0, 2.0, 0.7};
  OdometryIntegrator odo(start, {});
  // 1 m/s on a circle of radius 0.5 m: one turn takes π s, i.e. 157.08 steps; use 200 steps
  // of π/200 s so that the turn closes exactly.
  const double dt = kPi / 200;
  std::int64_t t = 0;
  double max_excursion = 0.0;
  for (int i = 0; i < 200; ++i) {
    odo.integrate(arc(1.0, 2.0, dt), t += 15'707'963, 15'707'963);
    max_excursion =
        std::max(max_excursion, std::hypot(odo.pose().x - start.x, odo.pose().y - start.y));
  }
  EXPECT_NEAR(max_excursion, 1.0, 1e-9);  // it went round: the diameter is 1 m
  EXPECT_NEAR(odo.pose().x, start.x, 1e-9);
  EXPECT_NEAR(odo.pose().y, start.y, 1e-9);
  EXPECT_NEAR(core::angleDiff(odo.pose().theta, start.theta), 0.0, 1e-9);
}

TEST(OdometryIntegrator, CovarianceGrowsWithTheTravelledDistanceOnly) {
  OdometryIntegrator odo({0, 0, 0},
                         {.translation = 1e-3, .rotation = 2e-3, .rotation_per_metre = 5e-4});
  EXPECT_TRUE(odo.covariance().isZero());
  std::int64_t t = 0;
  for (int i = 0; i < 20; ++i) odo.integrate({0, 0, 0}, t += kDt, kDt);  // standing still
  EXPECT_TRUE(odo.covariance().isZero());

  double last_trace = 0.0;
  for (int metre = 1; metre <= 3; ++metre) {
    for (int i = 0; i < 50; ++i) odo.integrate({0.02, 0.0, 0.0}, t += kDt, kDt);
    const Eigen::Matrix3d& s = odo.covariance();
    EXPECT_GT(s.trace(), last_trace);
    last_trace = s.trace();
    EXPECT_TRUE(s.isApprox(s.transpose()));
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s).eigenvalues().minCoeff(), -1e-15);
    // Straight along x: the along-track variance is k_t·d exactly; the heading variance k_rt·d.
    EXPECT_NEAR(s(0, 0), 1e-3 * metre, 1e-12);
    EXPECT_NEAR(s(2, 2), 5e-4 * metre, 1e-12);
    // The heading uncertainty spreads into the cross-track direction: more than k_t·d.
    EXPECT_GT(s(1, 1), 1e-3 * metre);
  }
  const double before_turn = odo.covariance()(2, 2);
  odo.integrate({0.0, 0.0, 0.5}, t += kDt, kDt);
  EXPECT_NEAR(odo.covariance()(2, 2), before_turn + 2e-3 * 0.5, 1e-12);
}

TEST(OdometryIntegrator, EstimateAtInterpolatesWithinTheHistory) {
  OdometryIntegrator odo({0, 0, kPi - 0.05}, {});
  ASSERT_TRUE(odo.estimateAt(0).has_value());  // before any odometry: the start pose
  EXPECT_DOUBLE_EQ(odo.estimateAt(0)->pose.theta, kPi - 0.05);
  odo.integrate({0.02, 0.0, 0.1}, 100, 20);  // the start pose sits at t = 80
  const auto start = odo.estimateAt(80);
  ASSERT_TRUE(start.has_value());
  EXPECT_DOUBLE_EQ(start->pose.theta, kPi - 0.05);
  const auto mid = odo.estimateAt(90);
  ASSERT_TRUE(mid.has_value());
  // Half way; the heading across ±π the short way round.
  EXPECT_NEAR(mid->pose.x, 0.5 * odo.pose().x, 1e-12);
  EXPECT_NEAR(mid->pose.y, 0.5 * odo.pose().y, 1e-12);
  EXPECT_NEAR(core::angleDiff(mid->pose.theta, kPi), 0.0, 1e-12);
  EXPECT_EQ(odo.estimateAt(79), std::nullopt);
  for (int i = 0; i < 100; ++i) odo.integrate({0, 0, 0}, 120 + 20 * i, 20);
  EXPECT_EQ(odo.estimateAt(100), std::nullopt);  // beyond the kept history
}

TEST(OdometryIntegrator, EstimateAtExtrapolatesTheLatestRateForAtMost100Ms) {
  OdometryIntegrator odo({0, 0, 0}, {});
  odo.integrate({0.0, 0.0, 0.0}, 0, 0);  // the board's first line: no interval, no motion
  EXPECT_EQ(odo.stamp(), 0);
  EXPECT_DOUBLE_EQ(odo.estimateAt(kDt)->pose.x, 0.0);  // no rate known yet: held
  odo.integrate({0.02, 0.0, 0.04}, kDt, kDt);          // 1 m/s, 2 rad/s
  const auto next = odo.estimateAt(2 * kDt);
  ASSERT_TRUE(next.has_value());
  const core::Pose2 expected = odo.pose().compose({0.02, 0.0, 0.04});
  EXPECT_NEAR(next->pose.x, expected.x, 1e-12);
  EXPECT_NEAR(next->pose.y, expected.y, 1e-12);
  EXPECT_NEAR(next->pose.theta, expected.theta, 1e-12);
  EXPECT_GT(next->covariance.trace(), odo.covariance().trace());
  const auto far = odo.estimateAt(kDt + 1'000'000'000);
  const core::Pose2 capped = odo.pose().compose({0.1, 0.0, 0.2});  // 100 ms of the rate
  EXPECT_NEAR(far->pose.x, capped.x, 1e-12);
  EXPECT_NEAR(far->pose.theta, capped.theta, 1e-12);
  // A zero-interval line at the latest stamp changes nothing, not even the rate.
  odo.integrate({0.0, 0.0, 0.0}, kDt, 0);
  EXPECT_NEAR(odo.estimateAt(2 * kDt)->pose.x, expected.x, 1e-12);
}

TEST(OdometryIntegrator, RejectsBadParameters) {
  EXPECT_THROW(OdometryIntegrator({std::nan(""), 0, 0}, {}), std::invalid_argument);
  EXPECT_THROW(OdometryIntegrator({0, 0, 0}, {.translation = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace omni::environment_model

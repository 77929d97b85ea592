#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/geometry/pose2.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);    // +π is inside (−π, π]
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);   // −π is not, it maps to +π
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-7 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(1e3), std::remainder(1e3, 2 * kPi), 1e-9);
}

TEST(WrapAngle, RandomAnglesStayInRangeAndKeepDirection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = d(rng);
    const double w = wrapAngle(a);
    ASSERT_GT(w, -kPi);
    ASSERT_LE(w, kPi);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9);
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(AngleDiff, TakesTheShortWayAround) {
  EXPECT_NEAR(angleDiff(kPi - 0.1, -kPi + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angleDiff(-kPi + 0.1, kPi - 0.1), 0.2, 1e-12);
}

TEST(Pose2, FrameChangesAreInverse) {
  const Pose2 pose{1.0, -2.0, 0.7};
  const Vec2 local(0.3, 0.4);
  const Vec2 parent = pose.toParent(local);
  EXPECT_NEAR((pose.toLocal(parent) - local).norm(), 0.0, 1e-12);
  // Distances are preserved by a rigid motion.
  EXPECT_NEAR((parent - pose.position()).norm(), 0.5, 1e-12);
}

TEST(Pose2, QuarterTurnMapsXToY) {
  const Pose2 pose{0.0, 0.0, kPi / 2};
  const Vec2 p = pose.toParent(Vec2(1.0, 0.0));
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
}

TEST(Pose2, ComposeWithInverseIsIdentity) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 p{d(rng), d(rng), d(rng)};
    const Pose2 id = p.compose(p.inverse());
    ASSERT_NEAR(id.x, 0.0, 1e-12);
    ASSERT_NEAR(id.y, 0.0, 1e-12);
    ASSERT_NEAR(wrapAngle(id.theta), 0.0, 1e-12);
    // Composition is associative with point mapping.
    const Pose2 q{d(rng), d(rng), d(rng)};
    const Vec2 v(d(rng), d(rng));
    ASSERT_NEAR((p.compose(q).toParent(v) - p.toParent(q.toParent(v))).norm(), 0.0, 1e-9);
  }
}

TEST(Velocity, WorldAndRobotFramesRoundTrip) {
  const Vec2 v(1.0, 0.5);
  for (double th = -3.0; th < 3.0; th += 0.37) {
    const Vec2 w = robotToWorldVelocity(v, th);
    EXPECT_NEAR(w.norm(), v.norm(), 1e-12);
    EXPECT_NEAR((worldToRobotVelocity(w, th) - v).norm(), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace omni::core

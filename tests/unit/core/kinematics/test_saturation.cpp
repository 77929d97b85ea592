#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/kinematics/saturation.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
const RobotGeometry kField = RobotGeometry::fieldPlayer();
constexpr double kLimit = 1.9;
constexpr double kTol = 1e-9;

double maxWheel(const Eigen::Vector3d& v) {
  return inverseKinematicsRobot(kField, v).cwiseAbs().maxCoeff();
}

bool translationFeasible(const Eigen::Vector3d& v) {
  return maxWheel({v.x(), v.y(), 0.0}) <= kLimit;
}

double cross(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

TEST(Saturation, DenseRandomCommandsStayWithinLimitsAndKeepThePriority) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> speed(-3.5, 3.5);
  std::uniform_real_distribution<double> rate(-16.0, 16.0);
  int translation_feasible = 0;
  int rotation_feasible = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d desired(speed(rng), speed(rng), rate(rng));
    for (MotionPriority p : {MotionPriority::kTranslation, MotionPriority::kRotation}) {
      const AllocatedCommand out = allocateSaturation(kField, desired, p);
      ASSERT_TRUE(out.velocity.allFinite());
      ASSERT_LE(maxWheel(out.velocity), kLimit + kTol) << desired.transpose();
      // The translation keeps its direction (it is only ever scaled down).
      ASSERT_NEAR(cross(out.velocity, desired), 0.0, 1e-9);
      ASSERT_GE(out.velocity.head<2>().dot(desired.head<2>()), 0.0);
      ASSERT_LE(out.velocity.head<2>().norm(), desired.head<2>().norm() + 1e-12);
      // Nothing is given up that the wheels could have carried: either the command is
      // unchanged or some wheel sits on its limit.
      if (out.saturated) {
        ASSERT_NEAR(maxWheel(out.velocity), kLimit, kTol);
      }
      ASSERT_EQ(out.saturated, out.velocity != desired);
      if (p == MotionPriority::kTranslation && translationFeasible(desired)) {
        ++translation_feasible;
        ASSERT_EQ(out.velocity.x(), desired.x());
        ASSERT_EQ(out.velocity.y(), desired.y());
        ASSERT_FALSE(out.priority_reduced);
      }
      if (p == MotionPriority::kRotation && 0.195 * std::abs(desired.z()) <= kLimit) {
        ++rotation_feasible;
        ASSERT_EQ(out.velocity.z(), desired.z());
        ASSERT_FALSE(out.priority_reduced);
      }
    }
  }
  // Both branches were exercised substantially.
  EXPECT_GT(translation_feasible, 3000);
  EXPECT_GT(rotation_feasible, 3000);
}

TEST(Saturation, FeasibleCommandsAreReturnedUnchanged) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  std::uniform_real_distribution<double> rate(-4.0, 4.0);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d desired(speed(rng), speed(rng), rate(rng));
    if (maxWheel(desired) > kLimit) continue;
    ++checked;
    for (MotionPriority p : {MotionPriority::kTranslation, MotionPriority::kRotation}) {
      const AllocatedCommand out = allocateSaturation(kField, desired, p);
      ASSERT_EQ(out.velocity, desired);
      ASSERT_FALSE(out.saturated);
      ASSERT_FALSE(out.priority_reduced);
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(OmegaBounds, EachEndPutsOneWheelExactlyOnTheLimit) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> speed(-1.2, 1.2);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d v(speed(rng), speed(rng));
    const OmegaBounds b = omegaBoundsForTranslation(kField, v);
    ASSERT_FALSE(b.empty());  // |v| ≤ 1.7 < q̇_m: every direction leaves room to rotate
    ASSERT_LE(b.lower, 0.0);
    ASSERT_GE(b.upper, 0.0);
    const Eigen::Vector3d at_lower = inverseKinematicsRobot(kField, {v.x(), v.y(), b.lower});
    const Eigen::Vector3d at_upper = inverseKinematicsRobot(kField, {v.x(), v.y(), b.upper});
    ASSERT_NEAR(at_lower.minCoeff(), -kLimit, 1e-12);
    ASSERT_LE(at_lower.maxCoeff(), kLimit + 1e-12);
    ASSERT_NEAR(at_upper.maxCoeff(), kLimit, 1e-12);
    ASSERT_GE(at_upper.minCoeff(), -kLimit - 1e-12);
    // Just outside, a wheel exceeds the limit.
    ASSERT_GT(maxWheel({v.x(), v.y(), b.lower - 1e-6}), kLimit);
    ASSERT_GT(maxWheel({v.x(), v.y(), b.upper + 1e-6}), kLimit);
  }
  // Standing still the bounds are ±q̇_m/L_w.
  const OmegaBounds still = omegaBoundsForTranslation(kField, Eigen::Vector2d::Zero());
  EXPECT_NEAR(still.lower, -1.9 / 0.195, 1e-12);
  EXPECT_NEAR(still.upper, 1.9 / 0.195, 1e-12);
  // At top speed along 0° two wheels are at ±q̇_m: no rotation is left.
  const OmegaBounds top = omegaBoundsForTranslation(kField, {topTranslationSpeed(kField, 0.0), 0.0});
  EXPECT_NEAR(top.lower, 0.0, 1e-12);
  EXPECT_NEAR(top.upper, 0.0, 1e-12);
  EXPECT_TRUE(omegaBoundsForTranslation(kField, {3.0, 0.0}).empty());
}

TEST(Saturation, TranslationPriorityClipsOmegaIntoTheBounds) {
  const Eigen::Vector3d desired(1.0, 0.5, 8.0);
  const OmegaBounds b = omegaBoundsForTranslation(kField, desired.head<2>());
  const AllocatedCommand out = allocateSaturation(kField, desired, MotionPriority::kTranslation);
  EXPECT_TRUE(out.saturated);
  EXPECT_FALSE(out.priority_reduced);
  EXPECT_EQ(out.velocity.head<2>(), desired.head<2>());
  EXPECT_EQ(out.velocity.z(), b.upper);
}

TEST(Saturation, InfeasibleTranslationIsScaledAlongItsDirection) {
  // 3 m/s sideways (φ = 90°): the back wheel alone limits it to 1.9 m/s; no rotation.
  for (double omega : {2.0, -2.0}) {
    const AllocatedCommand left =
        allocateSaturation(kField, {0.0, 3.0, omega}, MotionPriority::kTranslation);
    EXPECT_TRUE(left.priority_reduced);
    EXPECT_NEAR(left.velocity.x(), 0.0, 1e-12);
    EXPECT_NEAR(left.velocity.y(), 1.9, 1e-12);
    EXPECT_EQ(left.velocity.z(), 0.0);
  }
  // Along 0° the robot's top speed 2.19 m/s leaves no rotation at all.
  const AllocatedCommand fast =
      allocateSaturation(kField, {5.0, 0.0, 1.0}, MotionPriority::kTranslation);
  EXPECT_NEAR(fast.velocity.x(), 2.0 * 1.9 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(fast.velocity.z(), 0.0, 1e-12);
}

TEST(Saturation, RotationPriorityKeepsOmegaAndScalesTheTranslation) {
  const double phi = 0.4;
  const Eigen::Vector3d desired(3.0 * std::cos(phi), 3.0 * std::sin(phi), 5.0);
  const AllocatedCommand out = allocateSaturation(kField, desired, MotionPriority::kRotation);
  EXPECT_EQ(out.velocity.z(), 5.0);
  EXPECT_NEAR(out.velocity.head<2>().norm(), maxTranslationSpeed(kField, phi, 5.0), 1e-12);
  EXPECT_NEAR(std::atan2(out.velocity.y(), out.velocity.x()), phi, 1e-12);
  // The thesis' symmetric bound (3.29–3.31), (q̇_m − L_w|ω|)/max_i|cos(φ − β_i)|, is a subset
  // of the exact one: the allocation never gives less.
  const double symmetric = (kLimit - 0.195 * 5.0) / maxWheel({std::cos(phi), std::sin(phi), 0.0});
  EXPECT_GE(out.velocity.head<2>().norm(), symmetric - 1e-12);
}

TEST(Saturation, InfeasibleRotationIsClippedAndTranslationDropped) {
  const AllocatedCommand out = allocateSaturation(kField, {1.0, 1.0, -20.0}, MotionPriority::kRotation);
  EXPECT_TRUE(out.priority_reduced);
  EXPECT_EQ(out.velocity.head<2>(), Eigen::Vector2d::Zero());
  EXPECT_NEAR(out.velocity.z(), -1.9 / 0.195, 1e-12);
}

TEST(Saturation, NonFiniteCommandsBecomeStandstill) {
  for (MotionPriority p : {MotionPriority::kTranslation, MotionPriority::kRotation}) {
    const AllocatedCommand out = allocateSaturation(kField, {std::nan(""), 0.5, 1.0}, p);
    EXPECT_EQ(out.velocity, Eigen::Vector3d::Zero());
    EXPECT_TRUE(out.saturated);
    EXPECT_TRUE(allocateSaturation(kField, {0.0, 0.0, INFINITY}, p).velocity.isZero());
  }
}

}  // namespace
}  // namespace omni::core

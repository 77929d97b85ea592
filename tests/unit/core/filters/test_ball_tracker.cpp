#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/filters/ball_tracker.hpp"

namespace omni::core {
namespace {

constexpr double kDt = kBallTrackingNominalDt;

TEST(BallTracker, StartsAtTheFirstMeasurementWithZeroVelocity) {
  BallTracker t;
  EXPECT_FALSE(t.initialized());
  t.predict(kDt);  // nothing to predict yet
  EXPECT_EQ(t.state().position, Eigen::Vector2d::Zero());
  EXPECT_TRUE(t.update({1.0, -2.0}).ok());
  EXPECT_TRUE(t.initialized());
  EXPECT_EQ(t.state().position, Eigen::Vector2d(1.0, -2.0));
  EXPECT_EQ(t.state().velocity, Eigen::Vector2d::Zero());
  t.reset();
  EXPECT_FALSE(t.initialized());
}

TEST(BallTracker, DefaultsAreTheThesisHInfinityFiltersPerAxis) {
  const BallTracker t;
  EXPECT_EQ(t.kind(), FilterKind::kHInfinity);
  const auto* x = dynamic_cast<const HInfFilter*>(&t.xFilter());
  const auto* y = dynamic_cast<const HInfFilter*>(&t.yFilter());
  ASSERT_NE(x, nullptr);
  ASSERT_NE(y, nullptr);
  EXPECT_DOUBLE_EQ(x->params().gamma, 2.0);
  EXPECT_DOUBLE_EQ(y->params().gamma, 1.5);
  const BallTracker k(BallTrackerConfig{.kind = FilterKind::kKalman});
  const auto* kx = dynamic_cast<const KalmanFilter*>(&k.xFilter());
  const auto* ky = dynamic_cast<const KalmanFilter*>(&k.yFilter());
  ASSERT_NE(kx, nullptr);
  ASSERT_NE(ky, nullptr);
  EXPECT_DOUBLE_EQ(kx->params().accel_variance, 0.01);
  EXPECT_DOUBLE_EQ(ky->params().accel_variance, 1.0);
}

TEST(BallTracker, TracksAPlanarConstantVelocityBallWithEitherFilter) {
  for (FilterKind kind : {FilterKind::kKalman, FilterKind::kHInfinity}) {
    BallTracker t(BallTrackerConfig{.kind = kind});
    std::mt19937 rng(21);
    std::normal_distribution<double> noise(0.0, 0.01);
    const Eigen::Vector2d p0(0.5, -1.0);
    const Eigen::Vector2d v(0.8, -0.6);
    for (int k = 0; k < 1000; ++k) {
      const Eigen::Vector2d truth = p0 + v * kDt * k;
      t.update(truth + Eigen::Vector2d(noise(rng), noise(rng)));
      t.predict(kDt);
    }
    const Eigen::Vector2d truth_next = p0 + v * kDt * 1000;
    EXPECT_LT((t.state().position - truth_next).norm(), 0.02);
    EXPECT_LT((t.state().velocity - v).norm(), 0.05);
  }
}

TEST(BallTracker, AxesAreIndependent) {
  BallTracker t(BallTrackerConfig{.kind = FilterKind::kKalman});
  for (int k = 0; k < 200; ++k) {
    t.update({1.5 * kDt * k, 0.7});  // moves along x only
    t.predict(kDt);
  }
  EXPECT_NEAR(t.state().position.y(), 0.7, 1e-12);
  EXPECT_NEAR(t.state().velocity.y(), 0.0, 1e-12);
  EXPECT_GT(t.state().velocity.x(), 1.0);
}

TEST(BallTracker, CopiesAreIndependent) {
  BallTracker a;
  a.update({0.0, 0.0});
  BallTracker b = a;
  b.predict(kDt);
  b.update({1.0, 1.0});
  EXPECT_EQ(a.state().position, Eigen::Vector2d::Zero());
  EXPECT_NE(b.state().position, Eigen::Vector2d::Zero());
  a = b;
  EXPECT_EQ(a.state().position, b.state().position);
}

TEST(BallTracker, ReportsRejectedMeasurementsAndViolatedConditions) {
  BallTracker t;
  EXPECT_EQ(t.update({NAN, 0.0}).x, StepStatus::kMeasurementRejected);
  EXPECT_FALSE(t.initialized());
  t.update({0.0, 0.0});
  const BallUpdateStatus s = t.update({0.1, INFINITY});
  EXPECT_EQ(s.y, StepStatus::kMeasurementRejected);
  EXPECT_FALSE(s.ok());
  EXPECT_THROW(t.predict(-kDt), std::invalid_argument);

  BallTrackerConfig too_large;
  too_large.hinf_y.gamma = 50.0;
  BallTracker v(too_large);
  bool seen = false;
  for (int k = 0; k < 100; ++k) {
    const BallUpdateStatus st = v.update({0.01 * k, 0.02 * k});
    seen = seen || st.y == StepStatus::kConditionViolated;
    v.predict(kDt);
  }
  EXPECT_TRUE(seen);
  EXPECT_GT(v.yFilter().conditionViolations(), 0u);
  EXPECT_TRUE(v.state().position.allFinite());
}

TEST(BallTracker, ValidatesTheSelectedParameters) {
  BallTrackerConfig bad;
  bad.hinf_x.measurement_weight = 0.0;
  EXPECT_THROW(BallTracker{bad}, std::invalid_argument);
  bad.kind = FilterKind::kKalman;  // the H∞ parameters are not used then
  EXPECT_NO_THROW(BallTracker{bad});
}

}  // namespace
}  // namespace omni::core

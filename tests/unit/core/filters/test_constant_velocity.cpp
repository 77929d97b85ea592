#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "core/filters/constant_velocity.hpp"

namespace omni::core {
namespace {

namespace cv = constant_velocity;

TEST(ConstantVelocity, TransitionsCompose) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(0.0, 0.5);
  for (int i = 0; i < 100; ++i) {
    const double a = d(rng);
    const double b = d(rng);
    EXPECT_TRUE((cv::transition(a) * cv::transition(b)).isApprox(cv::transition(a + b), 1e-12));
  }
  EXPECT_TRUE(cv::transition(0.0).isIdentity());
}

TEST(ConstantVelocity, NoiseInputIsTheMotionUnderAHeldAcceleration) {
  // Integrate p̈ = a over T with fine steps (any fine integrator must land on the same point) and compare with A x + B a.
  const double t = 0.02;
  const double accel = -3.7;
  const AxisVector x0(0.4, 1.2);
  double p = x0(0);
  double v = x0(1);
  const int n = 10000;
  const double h = t / n;
  for (int i = 0; i < n; ++i) {
    p += v * h + 0.5 * accel * h * h;
    v += accel * h;
  }
  const AxisVector model = cv::transition(t) * x0 + cv::noiseInput(t) * accel;
  EXPECT_NEAR(model(0), p, 1e-10);
  EXPECT_NEAR(model(1), v, 1e-10);
}

TEST(ConstantVelocity, MeasurementSeesOnlyThePosition) {
  const AxisVector x(2.5, -7.0);
  EXPECT_DOUBLE_EQ(cv::measurement() * x, 2.5);
}

TEST(ConstantVelocity, ProcessCovarianceIsRankOneAlongTheNoiseInput) {
  const double t = 0.04;
  const double var = 0.3;
  const AxisMatrix q = cv::processCovariance(t, var);
  const AxisVector b = cv::noiseInput(t);
  EXPECT_DOUBLE_EQ(q(0, 1), q(1, 0));
  EXPECT_NEAR(q.determinant(), 0.0, 1e-18);
  // The variance of the state change along B is var·|B|⁴ / |B|²; across B it is zero.
  const AxisVector across(-b(1), b(0));
  EXPECT_NEAR(across.dot(q * across), 0.0, 1e-18);
  EXPECT_NEAR(b.dot(q * b), var * b.squaredNorm() * b.squaredNorm(), 1e-15);
}

}  // namespace
}  // namespace omni::core

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/filters/kalman_filter.hpp"
#include "filter_test_support.hpp"

namespace omni::core {
namespace {

using namespace filter_test;
constexpr double kDt = kBallTrackingNominalDt;

// Steady-state gains of the Kalman filter for the white-acceleration constant-velocity model
// are the α–β filter gains of Kalata (1984), a closed form from the tracking index
// λ = σ_w T² / σ_v: α = −(λ² + 8λ − (λ + 4)√(λ² + 8λ))/8, β = (λ² + 4λ − λ√(λ² + 8λ))/4,
// K = [α; β/T]. The filter only iterates (6.4–6.6), so agreement tests the recursion.
TEST(KalmanFilter, SteadyStateGainIsTheAlphaBetaClosedForm) {
  for (const KalmanAxisParams& params :
       {KalmanAxisParams::thesisX(), KalmanAxisParams::thesisY(),
        KalmanAxisParams{.accel_variance = 400.0, .measurement_variance = 0.01}}) {
    KalmanFilter f(params);
    for (int k = 0; k < 20000; ++k) {
      f.predict(kDt);
      f.update(0.0);
    }
    const double lambda =
        std::sqrt(params.accel_variance) * kDt * kDt / std::sqrt(params.measurement_variance);
    const double root = std::sqrt(lambda * lambda + 8.0 * lambda);
    const double alpha = -(lambda * lambda + 8.0 * lambda - (lambda + 4.0) * root) / 8.0;
    const double beta = (lambda * lambda + 4.0 * lambda - lambda * root) / 4.0;
    EXPECT_NEAR(f.gain()(0), alpha, 1e-9 + 1e-6 * alpha) << "lambda " << lambda;
    EXPECT_NEAR(f.gain()(1), beta / kDt, 1e-9 + 1e-6 * beta / kDt) << "lambda " << lambda;
  }
}

TEST(KalmanFilter, TracksARampWithGaussianNoise) {
  // Thesis case a): the ball moves at 1.5 m/s; the noise has the thesis' σ_v = 0.01 m.
  const double v = 1.5;
  const double sigma = 0.01;
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    const RampRun run = makeRamp(0.3, v, kDt, 1500, impulsiveNoise(rng, sigma, 0.0, 0.0));
    KalmanFilter f(KalmanAxisParams::thesisX(), AxisVector(run.measurement[0], 0.0));
    const FilterTrace t = runFilter(f, run, kDt);
    const std::size_t settled = 500;  // 10 s
    const auto pos_err = difference(t.position, run.truth_position);
    std::vector<double> vel_err(t.velocity.size());
    for (std::size_t i = 0; i < vel_err.size(); ++i) vel_err[i] = t.velocity[i] - v;
    // Averaging must beat the raw measurement, and the velocity, never measured, converges.
    EXPECT_LT(rms(pos_err, settled), 0.5 * sigma) << "seed " << seed;
    EXPECT_LT(rms(vel_err, settled), 0.02 * v) << "seed " << seed;
    EXPECT_LT(std::abs(vel_err.back()), 0.03 * v) << "seed " << seed;
  }
}

// On data drawn from its own model the filter is consistent: the normalised estimation error
// eᵀP⁻¹e is χ² with 2 degrees of freedom, mean 2.
TEST(KalmanFilter, IsConsistentOnItsOwnModel) {
  const KalmanAxisParams params = KalmanAxisParams::thesisY();
  for (unsigned seed : {5u, 6u, 7u}) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> w(0.0, std::sqrt(params.accel_variance));
    std::normal_distribution<double> v(0.0, std::sqrt(params.measurement_variance));
    std::normal_distribution<double> unit(0.0, 1.0);
    const Eigen::LLT<AxisMatrix> p0_chol(params.initial_covariance);
    double nees_sum = 0.0;
    int samples = 0;
    for (int run = 0; run < 200; ++run) {
      AxisVector truth = p0_chol.matrixL() * AxisVector(unit(rng), unit(rng));
      KalmanFilter f(params);  // x̂0 = 0, so x0 − x̂0 ~ N(0, P0) as the filter assumes
      for (int k = 0; k < 100; ++k) {
        f.update(truth(0) + v(rng));
        const AxisVector e = truth - f.state();
        nees_sum += e.dot(f.covariance().inverse() * e);
        ++samples;
        f.predict(kDt);
        truth = constant_velocity::transition(kDt) * truth +
                constant_velocity::noiseInput(kDt) * w(rng);
      }
    }
    EXPECT_NEAR(nees_sum / samples, 2.0, 0.2) << "seed " << seed;
  }
}

TEST(KalmanFilter, CovarianceStaysSymmetricPositiveDefinite) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> dt(0.001, 0.2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const KalmanAxisParams& params :
       {KalmanAxisParams::thesisX(), KalmanAxisParams::thesisY(),
        KalmanAxisParams{.accel_variance = 0.0, .measurement_variance = 1e-6}}) {
    KalmanFilter f(params);
    for (int k = 0; k < 20000; ++k) {
      f.predict(dt(rng));
      ASSERT_TRUE(symmetricPositiveDefinite(f.covariance())) << f.covariance();
      if (u(rng) < 0.8) {
        const AxisMatrix prior = f.covariance();
        f.update(u(rng));
        ASSERT_TRUE(symmetricPositiveDefinite(f.covariance())) << f.covariance();
        // A measurement never adds uncertainty: P⁻ − P⁺ is positive semi-definite.
        const AxisMatrix drop = prior - f.covariance();
        ASSERT_GE(drop.trace(), 0.0);
        ASSERT_GE(drop.determinant(), -1e-12 * prior.squaredNorm());
      }
    }
  }
}

TEST(KalmanFilter, UncertaintyGrowsWithoutMeasurements) {
  KalmanFilter f(KalmanAxisParams::thesisX(), AxisVector(1.0, -0.5));
  for (int k = 0; k < 50; ++k) {
    f.predict(kDt);
    f.update(1.0 - 0.5 * kDt * (k + 1));
  }
  const AxisVector x0 = f.state();
  AxisMatrix previous = f.covariance();
  for (int k = 1; k <= 200; ++k) {
    f.predict(kDt);
    EXPECT_GT(f.covariance()(0, 0), previous(0, 0));
    EXPECT_GT(f.covariance()(1, 1), previous(1, 1));
    // det A = 1 and the process noise adds a positive semi-definite term: det P cannot shrink.
    EXPECT_GE(f.covariance().determinant(), previous.determinant());
    previous = f.covariance();
    // Without measurements the estimate moves on at its own velocity.
    EXPECT_NEAR(f.state()(0), x0(0) + x0(1) * kDt * k, 1e-12);
    EXPECT_DOUBLE_EQ(f.state()(1), x0(1));
  }
}

TEST(KalmanFilter, RejectsNonFiniteMeasurementsAndBadTimeSteps) {
  KalmanFilter f;
  f.update(0.2);
  const AxisVector before = f.state();
  const AxisMatrix p_before = f.covariance();
  EXPECT_EQ(f.update(std::nan("")), StepStatus::kMeasurementRejected);
  EXPECT_EQ(f.update(INFINITY), StepStatus::kMeasurementRejected);
  EXPECT_EQ(f.state(), before);
  EXPECT_EQ(f.covariance(), p_before);
  EXPECT_THROW(f.predict(-0.01), std::invalid_argument);
  EXPECT_THROW(f.predict(std::nan("")), std::invalid_argument);
  EXPECT_EQ(f.update(0.3), StepStatus::kOk);
}

TEST(KalmanFilter, ResetRestoresTheInitialCovariance) {
  KalmanFilter f;
  for (int k = 0; k < 10; ++k) {
    f.predict(kDt);
    f.update(1.0);
  }
  f.reset(AxisVector(3.0, 1.0));
  EXPECT_EQ(f.state(), AxisVector(3.0, 1.0));
  EXPECT_EQ(f.covariance(), KalmanAxisParams::thesisX().initial_covariance);
}

TEST(KalmanFilter, ValidatesParameters) {
  auto make = [](KalmanAxisParams p) { return KalmanFilter(p); };
  EXPECT_THROW(make({.accel_variance = -1.0}), std::invalid_argument);
  EXPECT_THROW(make({.accel_variance = NAN}), std::invalid_argument);
  EXPECT_THROW(make({.measurement_variance = 0.0}), std::invalid_argument);
  EXPECT_THROW(make({.initial_covariance = AxisMatrix{{1.0, 0.5}, {0.0, 1.0}}}),
               std::invalid_argument);  // the non-symmetric printed P0 is refused
  EXPECT_THROW(make({.initial_covariance = AxisMatrix{{1.0, 2.0}, {2.0, 1.0}}}),
               std::invalid_argument);  // symmetric, indefinite
  EXPECT_NO_THROW(make({.accel_variance = 0.0}));
  EXPECT_THROW(KalmanFilter({}, AxisVector(NAN, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

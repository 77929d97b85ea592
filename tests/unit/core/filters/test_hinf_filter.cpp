#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/filters/hinf_filter.hpp"
#include "core/filters/kalman_filter.hpp"
#include "filter_test_support.hpp"

namespace omni::core {
namespace {

using namespace filter_test;
namespace cv = constant_velocity;
constexpr double kDt = kBallTrackingNominalDt;

AxisMatrix sqrtm(const AxisMatrix& m) {
  return Eigen::SelfAdjointEigenSolver<AxisMatrix>(m).operatorSqrt();
}

// The claim of ch. 6.3 (sup J < 1/γ): for every initial error, process noise and measurement
// noise, Σ_k ‖x_k − x̂_k‖²_Q ≤ (1/γ)(‖x_0 − x̂_0‖²_{P0⁻¹} + Σ_k ‖w_k‖²_{W⁻¹} + ‖v_k‖²_{V⁻¹}),
// as long as the existence condition holds at every step.
//
// The estimation error of a linear filter is linear in the disturbance d = (x_0 − x̂_0, w, v),
// so over a finite horizon the weighted errors are T·d̃ for the disturbances d̃ scaled to unit
// weight, and sup J is exactly σ_max(T)². T is measured here column by column from unit
// disturbances driven through the simulated truth and the filter under test.
struct EnergyGain {
  double sup_j = 0.0;
  std::size_t violations = 0;
};

template <class Filter, class Params>
EnergyGain finiteHorizonEnergyGain(const Params& params, const AxisMatrix& error_weight,
                                   const AxisMatrix& p0, double w_weight, double v_weight,
                                   int horizon) {
  const int n_dist = 2 + 2 * horizon;  // x_0 error (2), then w_k and v_k per step
  Eigen::MatrixXd t(2 * horizon, n_dist);
  const AxisMatrix p0_sqrt = sqrtm(p0);
  const AxisMatrix q_sqrt = sqrtm(error_weight);
  std::size_t violations = 0;
  for (int j = 0; j < n_dist; ++j) {
    AxisVector truth = j < 2 ? AxisVector(p0_sqrt.col(j)) : AxisVector::Zero();
    Filter f(params);  // x̂_0 = 0
    for (int k = 0; k < horizon; ++k) {
      const double v = j == 2 + 2 * k ? std::sqrt(v_weight) : 0.0;
      const double w = j == 3 + 2 * k ? std::sqrt(w_weight) : 0.0;
      f.update(truth(0) + v);
      t.block<2, 1>(2 * k, j) = q_sqrt * (truth - f.state());
      f.predict(kDt);
      truth = cv::transition(kDt) * truth + cv::noiseInput(kDt) * w;
    }
    violations += f.conditionViolations();
  }
  const double s = Eigen::BDCSVD<Eigen::MatrixXd>(t).singularValues()(0);
  return {s * s, violations};
}

EnergyGain hinfGain(const HInfAxisParams& p, int horizon = 150) {
  return finiteHorizonEnergyGain<HInfFilter>(p, p.error_weight, p.initial_weight,
                                             p.process_weight, p.measurement_weight, horizon);
}

// Thesis weights (ch. 6.5) with an initial weight for which the existence condition holds at
// every step at 50 Hz (with the printed P0 it does not, see ThesisParametersAt50Hz... below).
HInfAxisParams validX(double gamma) {
  HInfAxisParams p = HInfAxisParams::thesisX();
  p.gamma = gamma;
  p.initial_weight = AxisMatrix::Identity();
  return p;
}
HInfAxisParams validY(double gamma) {
  HInfAxisParams p = HInfAxisParams::thesisY();
  p.gamma = gamma;
  p.initial_weight = 0.01 * AxisMatrix::Identity();
  return p;
}

TEST(HInfFilter, EnergyGainFromDisturbanceToErrorStaysBelowOneOverGamma) {
  for (const HInfAxisParams& p : {validX(1.0), validX(2.0), validX(2.8), validY(1.5), validY(2.1)}) {
    const EnergyGain g = hinfGain(p);
    ASSERT_EQ(g.violations, 0u) << "gamma " << p.gamma;
    EXPECT_LT(g.sup_j, 1.0 / p.gamma) << "gamma " << p.gamma;
  }
}

TEST(HInfFilter, LargerGammaBuysALowerWorstCaseGain) {
  double previous = INFINITY;
  for (double gamma : {0.0, 1.0, 2.0, 2.8}) {
    const double sup_j = hinfGain(validX(gamma)).sup_j;
    EXPECT_LT(sup_j, previous) << "gamma " << gamma;
    previous = sup_j;
  }
  // The bound is not met by accident: near the largest admissible γ the γ = 0 filter with the
  // same weights (a Kalman filter with covariances W, V) has a worst case far above 1/γ.
  EXPECT_GT(hinfGain(validX(0.0)).sup_j, 1.0 / 2.8);
  EXPECT_GT(hinfGain(validX(2.8)).sup_j, 0.9 / 2.8);  // and the bound is nearly tight there
}

TEST(HInfFilter, ReducesToTheKalmanFilterAtGammaZero) {
  const KalmanAxisParams kp{.accel_variance = 0.7,
                            .measurement_variance = 0.003,
                            .initial_covariance = AxisMatrix{{0.5, 0.1}, {0.1, 0.2}}};
  const HInfAxisParams hp{.gamma = 0.0,
                          .error_weight = AxisMatrix::Identity(),
                          .process_weight = kp.accel_variance,
                          .measurement_weight = kp.measurement_variance,
                          .initial_weight = kp.initial_covariance};
  KalmanFilter kalman(kp, AxisVector(0.1, 0.0));
  HInfFilter hinf(hp, AxisVector(0.1, 0.0));
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> y(-1.0, 1.0);
  std::uniform_real_distribution<double> dt(0.005, 0.1);
  for (int k = 0; k < 500; ++k) {
    const double m = y(rng);
    kalman.update(m);
    hinf.update(m);
    ASSERT_TRUE(hinf.state().isApprox(kalman.state(), 1e-9)) << k;
    ASSERT_TRUE(hinf.covariance().isApprox(kalman.covariance(), 1e-9)) << k;
    const double h = dt(rng);
    kalman.predict(h);
    hinf.predict(h);
  }
}

// Impulsive, heavy-tailed measurement noise (1 m outliers on top of Gaussian noise), ramp truth
// (so w = 0). The realised energy ratio can never exceed sup J < 1/γ, whatever the noise
// distribution; consequently every single error obeys q_min·|e_k|² ≤ (1/γ)·D, with D the
// disturbance energy in the denominator of J.
TEST(HInfFilter, ErrorEnergyUnderOutliersIsBoundedByTheDisturbanceEnergy) {
  const HInfAxisParams p = validX(2.0);
  const double q_min = 0.01;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    const RampRun run = makeRamp(0.3, 1.5, kDt, 500, impulsiveNoise(rng, 0.01, 0.03, 1.0));
    HInfFilter f(p);  // x̂_0 = 0, true x_0 = (0.3, 1.5)
    const AxisVector e0(0.3, 1.5);
    double disturbance = e0.dot(p.initial_weight.inverse() * e0);
    double error_energy = 0.0;
    double worst = 0.0;
    for (std::size_t k = 0; k < run.measurement.size(); ++k) {
      f.update(run.measurement[k]);
      const double v = run.measurement[k] - run.truth_position[k];
      disturbance += v * v / p.measurement_weight;
      const AxisVector e = AxisVector(run.truth_position[k], 1.5) - f.state();
      error_energy += e.dot(p.error_weight * e);
      worst = std::max(worst, std::abs(e(0)));
      EXPECT_LE(q_min * e(0) * e(0), disturbance / p.gamma);
      f.predict(kDt);
    }
    ASSERT_EQ(f.conditionViolations(), 0u);
    EXPECT_LT(error_energy / disturbance, 1.0 / p.gamma) << "seed " << seed;
    EXPECT_LE(worst, std::sqrt(disturbance / (p.gamma * q_min))) << "seed " << seed;
  }
}

TEST(HInfFilter, TracksARampWithGaussianNoise) {
  const double v = 1.5;
  const double sigma = 0.01;
  for (const HInfAxisParams& p : {HInfAxisParams::thesisX(), HInfAxisParams::thesisY()}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      std::mt19937 rng(seed);
      const RampRun run = makeRamp(0.3, v, kDt, 1500, impulsiveNoise(rng, sigma, 0.0, 0.0));
      HInfFilter f(p, AxisVector(run.measurement[0], 0.0));
      const FilterTrace t = runFilter(f, run, kDt);
      const std::size_t settled = 500;  // 10 s
      const auto pos_err = difference(t.position, run.truth_position);
      std::vector<double> vel_err(t.velocity.size());
      for (std::size_t i = 0; i < vel_err.size(); ++i) vel_err[i] = t.velocity[i] - v;
      EXPECT_LT(rms(pos_err, settled), 0.5 * sigma) << "gamma " << p.gamma << " seed " << seed;
      EXPECT_LT(rms(vel_err, settled), 0.02 * v) << "gamma " << p.gamma << " seed " << seed;
      EXPECT_LT(std::abs(vel_err.back()), 0.03 * v) << "gamma " << p.gamma << " seed " << seed;
    }
  }
}

// Measured fact: with the printed parameters (P0 diagonals) at T = 20 ms the existence
// condition fails during the first second of both axes (large P0 lets the velocity weight of
// P⁻¹ fall below γ·Q). The filter reports it, stays finite, and the condition holds again once
// P has settled.
TEST(HInfFilter, ThesisParametersAt50HzViolateTheConditionOnlyInTheTransient) {
  for (const HInfAxisParams& p : {HInfAxisParams::thesisX(), HInfAxisParams::thesisY()}) {
    HInfFilter f(p);
    std::size_t last_violation = 0;
    for (std::size_t k = 1; k <= 1000; ++k) {
      const StepStatus s = f.update(0.3 + 1.5 * kDt * static_cast<double>(k));
      EXPECT_EQ(s == StepStatus::kOk, f.lastStepValid());
      if (s == StepStatus::kConditionViolated) {
        last_violation = k;
        EXPECT_LE(f.lastConditionMargin(), 0.0);
      }
      ASSERT_TRUE(f.state().allFinite());
      ASSERT_TRUE(symmetricPositiveDefinite(f.covariance()));
      f.predict(kDt);
    }
    EXPECT_GT(f.conditionViolations(), 0u) << "gamma " << p.gamma;
    EXPECT_LT(last_violation, 50u) << "gamma " << p.gamma;  // within the first second
    EXPECT_TRUE(f.lastStepValid());
    EXPECT_GT(f.lastConditionMargin(), 0.0);
  }
}

// With γ = 20 (ten times the thesis value) S = P⁻¹ − γQ̄ + CᵀV⁻¹C is indefinite whenever the
// prior comes from an H∞ correction; the fallback (γ = 0) correction shrinks P so that the next
// step may pass again. Either way every failure is reported and nothing turns non-finite.
TEST(HInfFilter, TooLargeGammaIsReportedAndTheStateStaysFinite) {
  HInfAxisParams p = HInfAxisParams::thesisX();
  p.gamma = 20.0;
  HInfFilter f(p, AxisVector(0.3, 0.0));
  std::mt19937 rng(3);
  const RampRun run = makeRamp(0.3, 1.5, kDt, 1000, impulsiveNoise(rng, 0.01, 0.0, 0.0));
  std::size_t reported = 0;
  for (std::size_t k = 0; k < run.measurement.size(); ++k) {
    const StepStatus s = f.update(run.measurement[k]);
    if (s == StepStatus::kConditionViolated) {
      ++reported;
      EXPECT_FALSE(f.lastStepValid());
      EXPECT_LE(f.lastConditionMargin(), 0.0);
    } else {
      EXPECT_EQ(s, StepStatus::kOk);
      EXPECT_TRUE(f.lastStepValid());
      EXPECT_GT(f.lastConditionMargin(), 0.0);
    }
    ASSERT_TRUE(f.state().allFinite());
    ASSERT_TRUE(symmetricPositiveDefinite(f.covariance()));
    f.predict(kDt);
  }
  EXPECT_EQ(reported, f.conditionViolations());
  EXPECT_GT(reported, run.measurement.size() / 3);
  // The fallback still tracks the ramp.
  EXPECT_NEAR(f.state()(0), run.truth_position.back() + 1.5 * kDt, 0.05);
  EXPECT_NEAR(f.state()(1), 1.5, 0.1);
}

TEST(HInfFilter, CovarianceStaysSymmetricPositiveDefinite) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> dt(0.001, 0.2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const HInfAxisParams& p : {HInfAxisParams::thesisX(), HInfAxisParams::thesisY(), validX(2.8)}) {
    HInfFilter f(p);
    for (int k = 0; k < 20000; ++k) {
      f.predict(dt(rng));
      ASSERT_TRUE(symmetricPositiveDefinite(f.covariance())) << f.covariance();
      if (u(rng) < 0.8) {
        f.update(u(rng));
        ASSERT_TRUE(symmetricPositiveDefinite(f.covariance())) << f.covariance();
      }
    }
  }
}

TEST(HInfFilter, UncertaintyGrowsWithoutMeasurements) {
  HInfFilter f(HInfAxisParams::thesisY());
  for (int k = 0; k < 100; ++k) {
    f.update(0.0);
    f.predict(kDt);
  }
  AxisMatrix previous = f.covariance();
  const AxisVector x0 = f.state();
  for (int k = 1; k <= 200; ++k) {
    f.predict(kDt);
    EXPECT_GT(f.covariance()(0, 0), previous(0, 0));
    EXPECT_GT(f.covariance()(1, 1), previous(1, 1));
    EXPECT_GE(f.covariance().determinant(), previous.determinant());
    previous = f.covariance();
    EXPECT_NEAR(f.state()(0), x0(0) + x0(1) * kDt * k, 1e-12);
  }
}

TEST(HInfFilter, RejectsNonFiniteMeasurements) {
  HInfFilter f;
  f.update(0.1);
  const AxisVector before = f.state();
  EXPECT_EQ(f.update(NAN), StepStatus::kMeasurementRejected);
  EXPECT_EQ(f.state(), before);
  EXPECT_THROW(f.predict(-1.0), std::invalid_argument);
}

TEST(HInfFilter, ValidatesParameters) {
  auto make = [](HInfAxisParams p) { return HInfFilter(p); };
  EXPECT_THROW(make({.gamma = -1.0}), std::invalid_argument);
  EXPECT_THROW(make({.gamma = INFINITY}), std::invalid_argument);
  EXPECT_THROW(make({.error_weight = AxisMatrix{{-0.1, 0.0}, {0.0, 0.1}}}), std::invalid_argument);
  EXPECT_THROW(make({.process_weight = 0.0}), std::invalid_argument);
  EXPECT_THROW(make({.measurement_weight = -2.0}), std::invalid_argument);
  // The printed, non-symmetric P0 of the thesis is refused; its diagonal is the default.
  EXPECT_THROW(make({.initial_weight = AxisMatrix{{30.0, 0.004}, {30.0, 2.0}}}),
               std::invalid_argument);
  EXPECT_EQ(HInfAxisParams::thesisX().initial_weight, (AxisMatrix{{30.0, 0.0}, {0.0, 2.0}}));
  EXPECT_NO_THROW(make({.error_weight = AxisMatrix::Zero()}));
}

}  // namespace
}  // namespace omni::core

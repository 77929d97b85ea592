#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/control/rotation_pd.hpp"
#include "core/geometry/pose2.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RotationPd, RejectsInvalidGains) {
  EXPECT_THROW(RotationPd({.k1 = 0.0}), std::invalid_argument);
  EXPECT_THROW(RotationPd({.k1 = -1.0}), std::invalid_argument);
  EXPECT_THROW(RotationPd({.k1 = NAN}), std::invalid_argument);
  EXPECT_THROW(RotationPd({.k2 = -0.1, .enforce_stability_condition = false}),
               std::invalid_argument);
  EXPECT_THROW(RotationPd({.k2 = INFINITY}), std::invalid_argument);
}

TEST(RotationPd, EnforcesTheStabilityConditionOnlyWhenAsked) {
  EXPECT_THROW(RotationPd({.k1 = 4.15, .k2 = 0.05}), std::invalid_argument);
  EXPECT_THROW(RotationPd({.k1 = 4.15, .k2 = 0.0515}), std::invalid_argument);  // strict
  EXPECT_NO_THROW(RotationPd({.k1 = 4.15, .k2 = 0.06}));
  EXPECT_NO_THROW(RotationPd({.k1 = 4.15, .k2 = 0.05, .enforce_stability_condition = false}));
  EXPECT_NO_THROW(RotationPd({.k1 = 4.15, .k2 = 0.0, .enforce_stability_condition = false}));
  EXPECT_TRUE(RotationPdParams{}.enforce_stability_condition);
}

TEST(RotationPd, DefaultsAreTheChapter44Gains) {
  const RotationPd pd;
  EXPECT_DOUBLE_EQ(pd.params().k1, 4.15);
  EXPECT_DOUBLE_EQ(pd.params().k2, 3.0);
}

TEST(RotationPd, ProportionalAndDerivativeActions) {
  const RotationPd pd({.k1 = 2.0, .k2 = 0.5});
  // At rest on the desired rate the command is k1·e.
  auto out = pd.compute({.theta = 0.1, .theta_desired = 0.4});
  EXPECT_NEAR(out.error, 0.3, 1e-12);
  EXPECT_NEAR(out.omega, 0.6, 1e-12);
  EXPECT_FALSE(out.saturated);
  // Already turning towards θ_d: the derivative term brakes.
  out = pd.compute({.theta = 0.1, .theta_desired = 0.4, .measured_rate = 0.6});
  EXPECT_NEAR(out.error_rate, -0.6, 1e-12);
  EXPECT_NEAR(out.omega, 2.0 * (0.3 - 0.5 * 0.6), 1e-12);
  // Aligned and turning with θ_d: no correction.
  out = pd.compute(
      {.theta = 1.0, .theta_desired = 1.0, .theta_desired_rate = 0.7, .measured_rate = 0.7});
  EXPECT_NEAR(out.omega, 0.0, 1e-12);
}

TEST(RotationPd, ErrorIsWrappedSoTheRobotTurnsTheShortWay) {
  const RotationPd pd;
  const auto out = pd.compute({.theta = -kPi + 0.1, .theta_desired = kPi - 0.1});
  EXPECT_NEAR(out.error, -0.2, 1e-12);
  EXPECT_LT(out.omega, 0.0);
  const auto back = pd.compute({.theta = kPi - 0.1, .theta_desired = -kPi + 0.1});
  EXPECT_NEAR(back.error, 0.2, 1e-12);
  EXPECT_GT(back.omega, 0.0);
}

TEST(Saturate, ClampsAndHandlesInvertedBounds) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-10.0, 10.0);
  for (int i = 0; i < 10000; ++i) {
    double lo = d(rng), hi = d(rng);
    if (lo > hi) std::swap(lo, hi);
    const double x = d(rng);
    const double y = saturate(x, lo, hi);
    ASSERT_GE(y, lo);
    ASSERT_LE(y, hi);
    if (x >= lo && x <= hi) {
      ASSERT_EQ(y, x);
    }
    // No admissible value: the midpoint minimises the larger of the two violations.
    if (lo < hi) {
      ASSERT_DOUBLE_EQ(saturate(x, hi, lo), 0.5 * (lo + hi));
    }
  }
  EXPECT_EQ(saturate(3.0, -INFINITY, INFINITY), 3.0);
}

TEST(RotationPd, OutputStaysWithinTheDynamicBounds) {
  const RotationPd pd;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(-10.0, 10.0), rate(-20.0, 20.0), bound(-8.0, 8.0);
  for (int i = 0; i < 10000; ++i) {
    double lo = bound(rng), hi = bound(rng);
    if (lo > hi) std::swap(lo, hi);
    const auto out = pd.compute({.theta = ang(rng),
                                 .theta_desired = ang(rng),
                                 .theta_desired_rate = rate(rng),
                                 .measured_rate = rate(rng),
                                 .lower_bound = lo,
                                 .upper_bound = hi});
    ASSERT_GE(out.omega, lo);
    ASSERT_LE(out.omega, hi);
    ASSERT_GT(out.error, -kPi);
    ASSERT_LE(out.error, kPi);
    ASSERT_EQ(out.saturated, out.omega != out.unsaturated);
  }
}

// The orientation loop over a fast first-order actuator lag τ (a stand-in for "no actuator
// dynamics": with τ → 0 the loop tends to the ideal plant θ̇ = ω of (3.5)). The derivative
// term uses the measured (lagged) rate. Integrated exactly over each held step.
struct LagLoop {
  double tau = 0.005;
  double dt = 1e-4;
  double theta = 0.0;
  double unwrapped = 0.0;  // total rotation since the start
  double rate = 0.0;       // the actuator's actual rotation rate

  RotationPdOutput step(const RotationPd& pd, double theta_d, double lo = -INFINITY,
                        double hi = INFINITY) {
    const auto out = pd.compute({.theta = theta,
                                 .theta_desired = theta_d,
                                 .measured_rate = rate,
                                 .lower_bound = lo,
                                 .upper_bound = hi});
    const double a = std::exp(-dt / tau);
    // ∫ rate over the step for rate → ω_cmd exponentially.
    const double turned = out.omega * dt + (rate - out.omega) * tau * (1.0 - a);
    rate = out.omega + (rate - out.omega) * a;
    unwrapped += turned;
    theta = wrapAngle(theta + turned);
    return out;
  }
};

TEST(RotationPd, ConvergesFromLargeErrorsWithTheQuotedPole) {
  // Thesis ch. 4.3: over the ideal plant the closed loop has the single pole
  // −k1/(1 + k1 k2) (k_a = 1); for k1 = 4.15, k2 = 3 that is −0.3086 1/s.
  const RotationPd pd;  // ch. 4.4 gains
  const double pole = 4.15 / (1.0 + 4.15 * 3.0);
  for (double e0 : {3.0, -3.0}) {
    SCOPED_TRACE(e0);
    LagLoop loop;
    const double theta_d = 0.4;
    loop.theta = wrapAngle(theta_d - e0);
    double e10 = 0.0, e15 = 0.0;
    double previous = std::abs(e0);
    for (int i = 1; i <= 400000; ++i) {
      loop.step(pd, theta_d);
      const double e = angleDiff(theta_d, loop.theta);
      ASSERT_LE(std::abs(e), previous + 1e-12);  // overdamped: no overshoot
      ASSERT_GE(e * e0, 0.0);
      previous = std::abs(e);
      if (i == 100000) e10 = e;
      if (i == 150000) e15 = e;
    }
    EXPECT_NEAR(std::log(e10 / e15) / 5.0, pole, 0.003 * pole);
    EXPECT_LT(std::abs(angleDiff(theta_d, loop.theta)), 1e-3);
    EXPECT_NEAR(loop.unwrapped, e0, 1e-3);
  }
}

TEST(RotationPd, WrapAroundClosedLoopTurnsTheShortWay) {
  const RotationPd pd;
  LagLoop loop;
  loop.theta = -kPi + 0.1;
  const double theta_d = kPi - 0.1;
  for (int i = 0; i < 400000; ++i) {
    loop.step(pd, theta_d);
    ASSERT_LE(loop.unwrapped, 1e-12);        // never turns the long (positive) way
    ASSERT_GE(loop.unwrapped, -0.2 - 1e-9);  // and never beyond the target
  }
  EXPECT_NEAR(loop.unwrapped, -0.2, 1e-3);
  EXPECT_NEAR(angleDiff(theta_d, loop.theta), 0.0, 1e-3);
}

TEST(RotationPd, SaturatedLoopStaysInBoundsAndConverges) {
  // Fixed bounds [−0.5, 0.8] rad/s: the saturation reduces the loop gain k_a, which the thesis
  // shows cannot destabilise it for k1, k2 > 0.
  const RotationPd pd;
  for (double e0 : {3.0, -3.0}) {
    LagLoop loop;
    loop.theta = wrapAngle(-e0);
    bool saturated_once = false;
    for (int i = 0; i < 600000; ++i) {
      const auto out = loop.step(pd, 0.0, -0.5, 0.8);
      ASSERT_GE(out.omega, -0.5);
      ASSERT_LE(out.omega, 0.8);
      saturated_once |= out.saturated;
    }
    EXPECT_TRUE(saturated_once);
    EXPECT_LT(std::abs(loop.theta), 1e-3);
  }
}

// Ideal integrator θ_{k+1} = θ_k + ω_k·dt with the rate measured over the previous cycle.
double idealIntegratorErrorAfter(const RotationPd& pd, int cycles) {
  constexpr double dt = 0.02;
  double theta = 0.5, last_rate = 0.0;
  for (int i = 0; i < cycles; ++i) {
    const double omega = pd.compute({.theta = theta, .measured_rate = last_rate}).omega;
    theta += omega * dt;
    last_rate = omega;
  }
  return std::abs(theta);
}

TEST(RotationPd, OverAnIdealIntegratorAOneCycleOldRateNeedsK1K2BelowOne) {
  // The sampled loop's characteristic polynomial z² + (k1k2 − 1 + k1 dt) z − k1k2 has root
  // product −k1k2: with the ch. 4.4 gains (k1k2 = 12.45) it diverges without actuator lag.
  EXPECT_GT(idealIntegratorErrorAfter(RotationPd(), 50), 1e3);
  EXPECT_LT(idealIntegratorErrorAfter(
                RotationPd({.k1 = 2.0, .k2 = 0.3, .enforce_stability_condition = true}), 2000),
            1e-6);
}

}  // namespace
}  // namespace omni::core

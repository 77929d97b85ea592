#pragma once
// Test-side helpers for the closed-loop checks: a classical RK4 step for the linearized model
// (3.5) and path geometry computed independently of the controllers under test.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace omni::core::test {

/// One classical Runge–Kutta step of ẋ = f(x).
template <int N>
Eigen::Matrix<double, N, 1> rk4Step(
    const std::function<Eigen::Matrix<double, N, 1>(const Eigen::Matrix<double, N, 1>&)>& f,
    const Eigen::Matrix<double, N, 1>& x, double dt) {
  const auto k1 = f(x);
  const auto k2 = f(x + 0.5 * dt * k1);
  const auto k3 = f(x + 0.5 * dt * k2);
  const auto k4 = f(x + dt * k3);
  return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// F(z) = √(1+z²) + ln(z / (1 + √(1+z²))) for z > 0: an antiderivative of √(1+z²)/z, so that
/// ż = −v·k·z/√(1+z²), the distance dynamics ẋ_n = v sin(arctan(−k x_n)) with z = k|x_n|,
/// integrates to F(z(t)) = F(z(0)) − v·k·t.
inline double approachPotential(double z) {
  const double w = std::sqrt(1.0 + z * z);
  return w + std::log(z / (1.0 + w));
}

/// |x_n(t)| of the exact exponential-approach dynamics from |x_n(0)| = d0 at speed v, gain k,
/// found by bisection (in log space) on the implicit solution above.
inline double exactApproachDistance(double d0, double k, double v, double t) {
  if (d0 <= 0.0) return 0.0;
  const double target = approachPotential(k * d0) - v * k * t;
  double lo = std::log(1e-300), hi = std::log(k * d0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (approachPotential(std::exp(mid)) < target ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi)) / k;
}

/// Distance from p to the infinite line through a with unit direction d, positive on the left.
inline double signedLineDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& d) {
  const Eigen::Vector2d r = p - a;
  return d.x() * r.y() - d.y() * r.x();
}

/// The eight of (4.27–4.28), x = a sin 2p, y = b sin p, evaluated directly from its formula.
struct EightCurve {
  double a = 1.8;
  double b = 1.2;
  Eigen::Vector2d at(double p) const { return {a * std::sin(2 * p), b * std::sin(p)}; }
  Eigen::Vector2d tangent(double p) const {
    return Eigen::Vector2d(2 * a * std::cos(2 * p), b * std::cos(p)).normalized();
  }
  /// Closest curve parameter to q: dense sampling, then a ternary-search refinement.
  double closestParameter(const Eigen::Vector2d& q) const {
    constexpr int kSamples = 4000;
    const double step = 2 * std::numbers::pi / kSamples;
    double best = 0.0, best_d = (at(0.0) - q).squaredNorm();
    for (int i = 1; i < kSamples; ++i) {
      const double d = (at(i * step) - q).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i * step;
      }
    }
    double lo = best - step, hi = best + step;
    for (int i = 0; i < 100; ++i) {  // ternary search: the distance is unimodal here
      const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      if ((at(m1) - q).squaredNorm() < (at(m2) - q).squaredNorm()) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    return 0.5 * (lo + hi);
  }
  double distance(const Eigen::Vector2d& q) const { return (at(closestParameter(q)) - q).norm(); }
};

}  // namespace omni::core::test

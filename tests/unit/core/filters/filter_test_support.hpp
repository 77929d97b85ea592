#pragma once
// Simulation helpers for the filter tests: a constant-velocity truth, noisy measurements and
// error statistics. Kept apart from the filters so that the tests judge them from outside.

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/filters/axis_filter.hpp"

namespace omni::core::filter_test {

/// True ramp p(t) = p0 + v·t sampled at T, with measurement noise drawn by `noise`.
struct RampRun {
  std::vector<double> truth_position;
  std::vector<double> measurement;
};

inline RampRun makeRamp(double p0, double v, double dt, int steps,
                        const std::function<double()>& noise) {
  RampRun run;
  for (int k = 0; k < steps; ++k) {
    const double p = p0 + v * dt * k;
    run.truth_position.push_back(p);
    run.measurement.push_back(p + noise());
  }
  return run;
}

/// Gaussian noise of std sigma plus, with probability p_outlier, an outlier of ±size.
inline std::function<double()> impulsiveNoise(std::mt19937& rng, double sigma, double p_outlier,
                                              double size) {
  return [&rng, sigma, p_outlier, size]() {
    std::normal_distribution<double> g(0.0, sigma);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double n = g(rng);
    if (u(rng) < p_outlier) n += (u(rng) < 0.5 ? -size : size);
    return n;
  };
}

/// Estimates after each update of a filter run over a ramp (update first, then predict).
struct FilterTrace {
  std::vector<double> position;
  std::vector<double> velocity;
};

inline FilterTrace runFilter(AxisFilter& f, const RampRun& run, double dt) {
  FilterTrace t;
  for (double y : run.measurement) {
    f.update(y);
    t.position.push_back(f.state()(0));
    t.velocity.push_back(f.state()(1));
    f.predict(dt);
  }
  return t;
}

inline double rms(const std::vector<double>& e, std::size_t from) {
  double s = 0.0;
  for (std::size_t i = from; i < e.size(); ++i) s += e[i] * e[i];
  return std::sqrt(s / static_cast<double>(e.size() - from));
}

inline double maxAbs(const std::vector<double>& e, std::size_t from) {
  double m = 0.0;
  for (std::size_t i = from; i < e.size(); ++i) m = std::max(m, std::abs(e[i]));
  return m;
}

inline std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  return d;
}

inline bool symmetricPositiveDefinite(const AxisMatrix& p) {
  return p.allFinite() && p(0, 1) == p(1, 0) && p(0, 0) > 0.0 && p.determinant() > 0.0;
}

}  // namespace omni::core::filter_test

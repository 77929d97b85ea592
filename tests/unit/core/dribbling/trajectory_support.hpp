#pragma once
// A smooth random robot trajectory with analytic derivatives, for finite-difference checks.

#include <cmath>
#include <random>

#include "core/geometry/pose2.hpp"

namespace omni::core::dribbling_test {

/// x(t), y(t), θ(t) each a constant-rate term plus two sinusoids.
class SmoothTrajectory {
 public:
  explicit SmoothTrajectory(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> amp(-1.0, 1.0);
    std::uniform_real_distribution<double> freq(0.3, 2.5);
    for (auto& c : channels_) {
      c.rate = amp(rng);
      for (auto& s : c.terms) s = {amp(rng), freq(rng), 3.0 * amp(rng)};
    }
  }

  Pose2 pose(double t) const { return {value(0, t, 0), value(1, t, 0), value(2, t, 0)}; }
  Vec2 velocity(double t) const { return {value(0, t, 1), value(1, t, 1)}; }
  Vec2 acceleration(double t) const { return {value(0, t, 2), value(1, t, 2)}; }
  double omega(double t) const { return value(2, t, 1); }
  double omegaDot(double t) const { return value(2, t, 2); }

 private:
  struct Sine {
    double a, w, phase;
  };
  struct Channel {
    double rate;
    Sine terms[2];
  };
  // The order-th time derivative of channel i.
  double value(int i, double t, int order) const {
    const Channel& c = channels_[i];
    double v = order == 0 ? c.rate * t : (order == 1 ? c.rate : 0.0);
    for (const Sine& s : c.terms) {
      const double arg = s.w * t + s.phase;
      if (order == 0) v += s.a * std::sin(arg);
      if (order == 1) v += s.a * s.w * std::cos(arg);
      if (order == 2) v -= s.a * s.w * s.w * std::sin(arg);
    }
    return v;
  }
  Channel channels_[3];
};

}  // namespace omni::core::dribbling_test

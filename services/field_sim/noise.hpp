#pragma once
// Seeded noise for the simulated sensors. Draws come from std::mt19937_64, whose output the C++
// standard fixes, and are turned into uniform/normal/Poisson variates by the formulas here
// rather than by <random>'s distributions (whose algorithms differ between standard
// libraries), so a seed reproduces the same run on every platform.

#include <cstdint>
#include <random>

#include "field_sim/drive_command.hpp"

namespace omni::field_sim {

/// The seed of one robot's noise stream: a splitmix64 mix of the simulation seed and the
/// robot's key. Streams of different robots are unrelated, and adding a robot leaves the
/// others' noise unchanged.
std::uint64_t robotStreamSeed(std::uint64_t seed, RobotKey key);

/// One deterministic stream of random variates.
class NoiseStream {
 public:
  explicit NoiseStream(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box–Muller; one pair per two draws, the second value kept).
  double normal();
  /// Normal with mean 0 and standard deviation sigma ≥ 0.
  double normal(double sigma) { return sigma * normal(); }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// Poisson with mean lambda ≥ 0 (Knuth's product method; lambda stays small here).
  int poisson(double lambda);

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace omni::field_sim

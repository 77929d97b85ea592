#include "field_sim/noise.hpp"

#include <cmath>
#include <numbers>

namespace omni::field_sim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t robotStreamSeed(std::uint64_t seed, RobotKey key) {
  const std::uint64_t robot = (std::uint64_t{key.team} << 8) | key.id;
  return splitmix64(splitmix64(seed) ^ splitmix64(robot + 0x51ED5EEDull));
}

double NoiseStream::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double NoiseStream::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double phi = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

int NoiseStream::poisson(double lambda) {
  if (!(lambda > 0.0)) return 0;
  const double limit = std::exp(-lambda);
  int k = 0;
  double product = uniform();
  while (product > limit && k < 1000) {
    ++k;
    product *= uniform();
  }
  return k;
}

}  // namespace omni::field_sim

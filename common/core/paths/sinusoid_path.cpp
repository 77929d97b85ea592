#include "core/paths/sinusoid_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omni::core {
namespace {

constexpr double kWaveNumber = 1.5;     // [1/m] ch. 7.4: y_r = sin(1.5 p)
constexpr double kMaxRange = 100.0;     // [m] far beyond any field; bounds the table size
constexpr double kNodesPerMetre = 1000.0;  // table density: 1 mm in x between nodes

// ch. 7.4 x_r = p, y_r = sin(1.5 p), with both derivatives.
CurveSample sinusoid(double p) {
  const double s = std::sin(kWaveNumber * p), c = std::cos(kWaveNumber * p);
  return {Vec2(p, s), Vec2(1.0, kWaveNumber * c), Vec2(0.0, -kWaveNumber * kWaveNumber * s)};
}

int checkedIntervals(double p_begin, double p_end) {
  if (!std::isfinite(p_begin) || !std::isfinite(p_end) || !(p_end > p_begin) ||
      p_end - p_begin > kMaxRange) {
    throw std::invalid_argument(
        "SinusoidPath: p_begin and p_end must be finite with 0 < p_end - p_begin <= 100");
  }
  return std::max(1024, static_cast<int>(std::ceil((p_end - p_begin) * kNodesPerMetre)));
}

}  // namespace

SinusoidPath::SinusoidPath(double p_begin, double p_end)
    : ParametricPath(sinusoid, p_begin, p_end, /*closed=*/false,
                     checkedIntervals(p_begin, p_end)) {}

}  // namespace omni::core

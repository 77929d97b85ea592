#include "core/paths/eight_path.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace omni::core {
namespace {

double checkedAmplitude(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("EightPath: ") + name +
                                " must be positive and finite");
  }
  return value;
}

}  // namespace

EightPath::EightPath(double x_amplitude, double y_amplitude)
    : ParametricPath(
          // (4.27–4.28) x_r = a sin 2p, y_r = b sin p, with both derivatives.
          [a = checkedAmplitude(x_amplitude, "x_amplitude"),
           b = checkedAmplitude(y_amplitude, "y_amplitude")](double p) {
            const double s1 = std::sin(p), c1 = std::cos(p);
            const double s2 = 2.0 * s1 * c1, c2 = c1 * c1 - s1 * s1;
            return CurveSample{Vec2(a * s2, b * s1), Vec2(2.0 * a * c2, b * c1),
                               Vec2(-4.0 * a * s2, -b * s1)};
          },
          0.0, 2.0 * std::numbers::pi, /*closed=*/true),
      x_amplitude_(x_amplitude),
      y_amplitude_(y_amplitude) {}

EightPath EightPath::pathFollowing() { return EightPath(1.8, 1.2); }

EightPath EightPath::dribbling() { return EightPath(1.8, 1.0); }

}  // namespace omni::core

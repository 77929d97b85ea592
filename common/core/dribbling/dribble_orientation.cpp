#include "core/dribbling/dribble_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/geometry/pose2.hpp"

namespace omni::core {

DribbleOrientation::DribbleOrientation(double k_theta) : k_theta_(k_theta) {
  if (!std::isfinite(k_theta) || k_theta < 0.0) {
    throw std::invalid_argument("DribbleOrientation k_theta must be finite and >= 0, got " +
                                std::to_string(k_theta));
  }
}

// (7.22)
double DribbleOrientation::deviation(double curvature, double desired_speed) const {
  constexpr double kHalfPi = 0.5 * std::numbers::pi;
  const double d = k_theta_ * curvature * desired_speed * desired_speed;
  if (std::isnan(d)) return 0.0;  // only for non-finite inputs (0·inf); keeps the result finite
  return std::clamp(d, -kHalfPi, kHalfPi);
}

// (7.23)
double DribbleOrientation::desiredOrientation(double path_heading, double curvature,
                                              double desired_speed) const {
  return wrapAngle(path_heading + deviation(curvature, desired_speed));
}

}  // namespace omni::core

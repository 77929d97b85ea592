#include "core/control/rotation_pd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/geometry/pose2.hpp"

namespace omni::core {

// (4.26) saturation function
double saturate(double x, double lower_bound, double upper_bound) {
  if (lower_bound > upper_bound) return 0.5 * (lower_bound + upper_bound);
  return std::clamp(x, lower_bound, upper_bound);
}

RotationPd::RotationPd(const RotationPdParams& params) : params_(params) {
  if (!(params.k1 > 0.0) || !std::isfinite(params.k1)) {
    throw std::invalid_argument("RotationPdParams: k1 must be finite and > 0");
  }
  if (!(params.k2 >= 0.0) || !std::isfinite(params.k2)) {
    throw std::invalid_argument("RotationPdParams: k2 must be finite and >= 0");
  }
  if (params.enforce_stability_condition && !(params.k2 > kMinStableDerivativeGain)) {
    throw std::invalid_argument(
        "RotationPdParams: k2 must be > 0.0515 (stability condition of ch. 4.3 with the "
        "actuator dynamics (3.21)); got " +
        std::to_string(params.k2));
  }
}

RotationPdOutput RotationPd::compute(const RotationPdInput& in) const {
  RotationPdOutput out;
  out.error = angleDiff(in.theta_desired, in.theta);
  out.error_rate = in.theta_desired_rate - in.measured_rate;
  out.unsaturated = params_.k1 * (out.error + params_.k2 * out.error_rate);  // (4.25) PD law
  out.omega = saturate(out.unsaturated, in.lower_bound, in.upper_bound);
  out.saturated = out.omega != out.unsaturated;
  return out;
}

}  // namespace omni::core

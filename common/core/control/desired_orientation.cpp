#include "core/control/desired_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omni::core {

OrientationReference constantOrientation(double angle) { return {wrapAngle(angle), 0.0}; }

CurvatureOrientation::CurvatureOrientation(const CurvatureOrientationParams& params)
    : params_(params) {
  if (!std::isfinite(params.coefficient)) {
    throw std::invalid_argument("CurvatureOrientationParams: coefficient must be finite");
  }
  if (!(params.curvature_step > 0.0) || !std::isfinite(params.curvature_step)) {
    throw std::invalid_argument(
        "CurvatureOrientationParams: curvature_step must be finite and > 0");
  }
}

OrientationReference CurvatureOrientation::evaluate(const Path& path, double s, double s_dot,
                                                    double desired_speed) const {
  const PathPoint p = path.at(s);
  const double lead = params_.coefficient * desired_speed * desired_speed;
  // Central difference; an open path's ends fall back to the one-sided difference.
  double lo = p.s - params_.curvature_step;
  double hi = p.s + params_.curvature_step;
  if (!path.closed()) {
    lo = std::max(lo, 0.0);
    hi = std::min(hi, path.length());
  }
  const double dc_ds = hi > lo ? (path.at(hi).curvature - path.at(lo).curvature) / (hi - lo) : 0.0;
  OrientationReference out;
  out.angle = wrapAngle(p.heading + lead * p.curvature);  // (4.29) desired orientation
  out.rate = s_dot * (p.curvature + lead * dc_ds);
  return out;
}

}  // namespace omni::core

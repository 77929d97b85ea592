#include "core/control/orthogonal_projection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/control/translation_input.hpp"

namespace omni::core {
namespace {

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("OrthogonalProjectionParams: ") + name +
                                " must be finite and > 0");
  }
}

}  // namespace

OrthogonalProjectionController::OrthogonalProjectionController(
    const OrthogonalProjectionParams& params)
    : params_(params) {
  requirePositive(params.gain, "gain (k)");
  requirePositive(params.lyapunov_kd, "lyapunov_kd (k_d)");
  requirePositive(params.lyapunov_ktheta, "lyapunov_ktheta (k_theta)");
  if (!(params.desired_speed >= 0.0) || !std::isfinite(params.desired_speed)) {
    throw std::invalid_argument(
        "OrthogonalProjectionParams: desired_speed (v_d) must be finite and >= 0");
  }
}

OrthogonalProjectionOutput OrthogonalProjectionController::compute(
    const Vec2& position, const Path& path, std::optional<double> hint) const {
  const PathProjection q = path.project(position, hint);
  OrthogonalProjectionOutput out;
  out.s = q.point.s;
  out.x_n = q.signed_distance;
  out.theta_p = q.point.heading;
  out.curvature = q.point.curvature;
  out.alpha_e = exponentialApproachAngle(params_.gain, out.x_n);  // (4.11)
  out.alpha = wrapAngle(out.alpha_e + out.theta_p);
  const Vec2 u = translationInput(params_.desired_speed, out.alpha);
  out.u1 = u.x();
  out.u2 = u.y();
  out.near_singularity = 1.0 - out.curvature * out.x_n < kMinProjectionDenominator;
  out.s_dot = projectionRate(params_.desired_speed, out.alpha_e, out.curvature, out.x_n);
  out.lyapunov = orthogonalProjectionLyapunov(params_.lyapunov_kd, params_.lyapunov_ktheta, out.x_n,
                                              out.alpha_e);
  return out;
}

// (4.4) rate of the orthogonal projection along the path
double projectionRate(double speed, double alpha_e, double curvature, double x_n) {
  const double denominator = std::max(1.0 - curvature * x_n, kMinProjectionDenominator);
  return speed * std::cos(alpha_e) / denominator;
}

// (4.14) Lyapunov candidate V = ½k_d x_n² + ½k_θ α_e²
double orthogonalProjectionLyapunov(double kd, double ktheta, double x_n, double alpha_e) {
  return 0.5 * kd * x_n * x_n + 0.5 * ktheta * alpha_e * alpha_e;
}

}  // namespace omni::core

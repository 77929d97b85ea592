#include "core/control/virtual_vehicle.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/control/translation_input.hpp"

namespace omni::core {
namespace {

// max over z of arctan(z)/(1 + z²), attained where 2z·arctan z = 1 (z ≈ 0.76538): the largest
// value |α_e|/(1 + (k1 y_e)²) takes over all y_e.
constexpr double kMaxAngleOverSpread = 0.41194928;

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("VirtualVehicleParams: ") + name +
                                " must be finite and > 0");
  }
}

void validate(const VirtualVehicleParams& p) {
  requirePositive(p.k1, "k1");
  requirePositive(p.k2, "k2");
  requirePositive(p.kp, "kp");
  requirePositive(p.ktheta, "ktheta");
  if (!(p.desired_speed >= 0.0) || !std::isfinite(p.desired_speed)) {
    throw std::invalid_argument(
        "VirtualVehicleParams: desired_speed (v_d) must be finite and >= 0");
  }
  if (!(p.min_denominator > 0.0 && p.min_denominator <= 1.0)) {
    throw std::invalid_argument("VirtualVehicleParams: min_denominator must be in (0, 1]");
  }
}

}  // namespace

// (4.23) virtual vehicle speed, denominator sign as derived (see header)
VirtualVehicleRate virtualVehicleRate(const VirtualVehicleParams& p, double alpha_e, double x_e,
                                      double y_e, double curvature) {
  const double spread = 1.0 + (p.k1 * y_e) * (p.k1 * y_e);
  VirtualVehicleRate out;
  out.denominator = 1.0 - p.k1 * p.ktheta * curvature * alpha_e / (p.kp * spread);
  out.limited = out.denominator < p.min_denominator;
  const double d = out.limited ? p.min_denominator : out.denominator;
  out.s_dot = (p.desired_speed * std::cos(alpha_e) + p.k2 * x_e) / d;
  return out;
}

double maxGuaranteedCurvature(const VirtualVehicleParams& p) {
  return (1.0 - p.min_denominator) * p.kp / (p.k1 * p.ktheta * kMaxAngleOverSpread);
}

// Lyapunov function above (4.18), k_x = k_y = k_p
double virtualVehicleLyapunov(double kp, double ktheta, double x_e, double y_e, double alpha_e) {
  return 0.5 * kp * (x_e * x_e + y_e * y_e) + 0.5 * ktheta * alpha_e * alpha_e;
}

VirtualVehicleController::VirtualVehicleController(std::shared_ptr<const Path> path,
                                                   const Vec2& start_position,
                                                   const VirtualVehicleParams& params)
    : params_(params) {
  validate(params_);
  reset(std::move(path), start_position);
}

void VirtualVehicleController::reset(std::shared_ptr<const Path> path, const Vec2& start_position) {
  if (!path) throw std::invalid_argument("VirtualVehicleController: path must not be null");
  path_ = std::move(path);
  s_ = path_->project(start_position).point.s;
}

void VirtualVehicleController::setArcLength(double s) { s_ = path_->normalize(s); }

VirtualVehicleOutput VirtualVehicleController::evaluate(const Vec2& position) const {
  return evaluateAt(position, s_);
}

VirtualVehicleOutput VirtualVehicleController::evaluateAt(const Vec2& position, double s) const {
  const PathPoint p = path_->at(s);
  // (x_e, y_e): R relative to the virtual vehicle, in the path frame at s.
  const Vec2 e = rotate(position - p.position, -p.heading);
  VirtualVehicleOutput out;
  out.s = p.s;
  out.x_e = e.x();
  out.y_e = e.y();
  out.theta_p = p.heading;
  out.curvature = p.curvature;
  out.alpha_e = exponentialApproachAngle(params_.k1, out.y_e);  // (4.22)
  out.alpha = wrapAngle(out.alpha_e + out.theta_p);
  const Vec2 u = translationInput(params_.desired_speed, out.alpha);
  out.u1 = u.x();
  out.u2 = u.y();
  const VirtualVehicleRate rate =
      virtualVehicleRate(params_, out.alpha_e, out.x_e, out.y_e, out.curvature);
  out.s_dot = rate.s_dot;
  out.denominator = rate.denominator;
  out.denominator_limited = rate.limited;
  out.lyapunov = virtualVehicleLyapunov(params_.kp, params_.ktheta, out.x_e, out.y_e, out.alpha_e);
  return out;
}

VirtualVehicleOutput VirtualVehicleController::step(const Vec2& position, double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("VirtualVehicleController::step: dt must be finite and >= 0");
  }
  const VirtualVehicleOutput out = evaluate(position);
  s_ = path_->normalize(s_ + out.s_dot * dt);
  return out;
}

}  // namespace omni::core

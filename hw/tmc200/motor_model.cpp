#include "tmc200/motor_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::hw::tmc200 {
namespace {

void requirePositive(const char* owner, const char* field, double v, bool allow_zero = false) {
  if (!std::isfinite(v) || v < 0.0 || (!allow_zero && v == 0.0)) {
    throw std::invalid_argument(std::string(owner) + ": " + field + " must be " +
                                (allow_zero ? "≥ 0" : "> 0") + " and finite, got " + std::to_string(v));
  }
}

}  // namespace

void MotorParameters::validate() const {
  requirePositive("MotorParameters", "torque_constant", torque_constant);
  requirePositive("MotorParameters", "resistance", resistance);
  requirePositive("MotorParameters", "inertia", inertia);
  requirePositive("MotorParameters", "viscous_friction", viscous_friction, true);
}

DcMotor::DcMotor(MotorParameters params) : params_(params) { params_.validate(); }

void DcMotor::step(double duty, double supply_v, double current_limit_a, double load_torque, double dt) {
  const double k = params_.torque_constant, r = params_.resistance, j = params_.inertia;
  const double b = params_.viscous_friction;
  duty = std::clamp(std::isfinite(duty) ? duty : 0.0, -1.0, 1.0);
  supply_v = std::max(0.0, supply_v);
  const double unlimited = (duty * supply_v - k * omega_) / r;
  if (current_limit_a > 0.0 && std::abs(unlimited) > current_limit_a) {
    // The stage holds the current at the limit: torque is fixed, only friction is implicit.
    const double i = std::copysign(current_limit_a, unlimited);
    omega_ = (omega_ + dt / j * (k * i + load_torque)) / (1.0 + dt * b / j);
    current_ = i;
    duty_ = supply_v > 0.0 ? std::clamp((i * r + k * omega_) / supply_v, -1.0, 1.0) : 0.0;
    return;
  }
  omega_ = (omega_ + dt / j * (k * duty * supply_v / r + load_torque)) / (1.0 + dt * (k * k / r + b) / j);
  current_ = (duty * supply_v - k * omega_) / r;
  duty_ = duty;
}

void DcMotor::coast(double load_torque, double dt) {
  const double j = params_.inertia, b = params_.viscous_friction;
  omega_ = (omega_ + dt / j * load_torque) / (1.0 + dt * b / j);
  current_ = 0.0;
  duty_ = 0.0;
}

void DcMotor::impose(double omega, double current_a, double supply_v) {
  omega_ = std::isfinite(omega) ? omega : 0.0;
  current_ = std::isfinite(current_a) ? current_a : 0.0;
  duty_ = supply_v > 0.0
              ? std::clamp((current_ * params_.resistance + params_.torque_constant * omega_) / supply_v, -1.0, 1.0)
              : 0.0;
}

double DcMotor::supplyPower(double supply_v) const { return std::max(0.0, duty_ * supply_v * current_); }

double VelocityPid::step(double error, int kp, int ki, int kd, double dt) {
  const double derivative = first_ || dt <= 0.0 ? 0.0 : (error - previous_error_) / dt;
  first_ = false;
  previous_error_ = error;
  const double p = kp / 16.0 * error;
  const double d = kd / 16.0 * derivative * 1e-3;
  const double trial = integral_ + error * dt;
  const double unsaturated = p + ki / 4.0 * trial + d;
  // Conditional integration: integrate only while it does not push further into saturation.
  if (std::abs(unsaturated) <= 1024.0 || (unsaturated > 0) != (error > 0)) integral_ = trial;
  return std::clamp(p + ki / 4.0 * integral_ + d, -1024.0, 1024.0);
}

void WindingThermal::step(double power_w, int tw, int ktn, int ktz, double dt) {
  const double tau = std::max(1, ktz);
  const double target = tw + power_w * ktn;
  // Exact for a constant power over the step.
  temperature_ = target + (temperature_ - target) * std::exp(-dt / tau);
}

void BatteryParameters::validate() const {
  requirePositive("BatteryParameters", "capacity_ah", capacity_ah);
  requirePositive("BatteryParameters", "empty_v", empty_v);
  if (!(full_v > empty_v) || !std::isfinite(full_v)) {
    throw std::invalid_argument("BatteryParameters: full_v must be finite and > empty_v");
  }
  requirePositive("BatteryParameters", "internal_resistance", internal_resistance, true);
  requirePositive("BatteryParameters", "idle_current_a", idle_current_a, true);
  if (!(initial_charge >= 0.0 && initial_charge <= 1.0)) {
    throw std::invalid_argument("BatteryParameters: initial_charge must be in [0, 1]");
  }
}

Battery::Battery(BatteryParameters params) : params_(params), charge_(params.initial_charge) {
  params_.validate();
}

void Battery::draw(double current_a, double dt) {
  const double i = std::max(0.0, std::isfinite(current_a) ? current_a : 0.0) + params_.idle_current_a;
  last_current_ = i;
  charge_ = std::max(0.0, charge_ - i * dt / 3600.0 / params_.capacity_ah);
}

double Battery::voltage() const {
  const double ocv = params_.empty_v + (params_.full_v - params_.empty_v) * charge_;
  return std::max(0.0, ocv - params_.internal_resistance * last_current_);
}

}  // namespace omni::hw::tmc200

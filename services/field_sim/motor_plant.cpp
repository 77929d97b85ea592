#include "field_sim/motor_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::field_sim {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("MotorDrivenPlant: ") + what);
}

}  // namespace

MotorGains motorGainsForPoles(const core::RobotGeometry& g, const core::DynamicParameters& p,
                              double p1, double p2) {
  if (!(p1 > 0.0 && p1 <= 1000.0 && p2 > 0.0 && p2 <= 1000.0)) {
    throw std::invalid_argument("motorGainsForPoles: p1 and p2 must be in (0, 1000] rad/s");
  }
  const Eigen::Matrix3d j = core::robotInverseJacobian(g);
  const double jx = (j.transpose() * j)(0, 0);
  const double r = p.wheel_radius;
  const double k = p.drive_gain / r * jx / (p.mass + p.wheel_inertia / (r * r) * jx);
  return {(p1 + p2) / k, p1 * p2 / k, p1 / (p1 + p2)};
}

MotorDrivenPlant::MotorDrivenPlant(const core::RobotGeometry& geometry,
                                   const core::DynamicParameters& params, const MotorGains& gains,
                                   double stall_torque, const Pose2& pose, double dt)
    : dynamics_(geometry, params), gains_(gains), stall_torque_(stall_torque), dt_(dt),
      jacobian_(core::robotInverseJacobian(geometry)) {
  require(dt > 0.0 && dt <= 0.01, "dt must be in (0, 0.01] s");
  require(gains.kp > 0.0 && std::isfinite(gains.kp), "gains.kp must be positive and finite");
  require(gains.ki >= 0.0 && std::isfinite(gains.ki), "gains.ki must be non-negative and finite");
  require(gains.setpoint_weight > 0.0 && gains.setpoint_weight <= 1.0,
          "gains.setpoint_weight must be in (0, 1]");
  require(stall_torque > 0.0 && std::isfinite(stall_torque),
          "stall_torque must be positive and finite");
  reset(pose);
}

void MotorDrivenPlant::step(const Eigen::Vector3d& commanded) {
  const Eigen::Vector3d q = wheelSpeeds();
  const double q0 = dynamics_.geometry().max_wheel_speed;  // the motors' no-load speed
  for (int i = 0; i < 3; ++i) {
    const double error = commanded(i) - q(i);
    const double integral = integral_(i) + error * dt_;
    const double demand =
        gains_.kp * (gains_.setpoint_weight * commanded(i) - q(i)) + gains_.ki * integral;
    // DC motor at full voltage: torque falls linearly from ±stall to 0 at the no-load speed.
    const double upper = stall_torque_ * (1.0 - q(i) / q0);
    const double lower = stall_torque_ * (-1.0 - q(i) / q0);
    // Conditional integration: the integrator only moves when it does not push further into
    // the torque bound (anti-windup).
    if (demand > upper) {
      torques_(i) = upper;
      if (error < 0.0) integral_(i) = integral;
    } else if (demand < lower) {
      torques_(i) = lower;
      if (error > 0.0) integral_(i) = integral;
    } else {
      torques_(i) = demand;
      integral_(i) = integral;
    }
  }
  state_ = dynamics_.step(state_, torques_, dt_);
}

Eigen::Vector3d MotorDrivenPlant::wheelSpeeds() const { return jacobian_ * state_.velocity; }

void MotorDrivenPlant::setPosition(const Vec2& position) {
  state_.pose.x = position.x();
  state_.pose.y = position.y();
}

void MotorDrivenPlant::reset(const Pose2& pose) {
  state_ = core::RobotState{pose, Eigen::Vector3d::Zero()};
  integral_.setZero();
  torques_.setZero();
}

}  // namespace omni::field_sim

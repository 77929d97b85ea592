#pragma once
// The "dynamic" plant: per-wheel PI motor controllers on the rigid-body model (3.16–3.18).
// robot_plant.hpp explains the choice; this file holds the controller and its tuning.

#include "field_sim/robot_plant.hpp"

namespace omni::field_sim {

/// Gains that place a translation's closed-loop poles (along x_m) at p1 and p2, with the
/// set-point zero cancelling p2, so a forward speed step answers like 1/(s/p1 + 1).
/// With K = (k_f/r)·(J_mᵀJ_m)_xx / (m + I_w/r²·(J_mᵀJ_m)_xx), the wheel-speed-to-acceleration
/// gain of that motion (wheel friction neglected in the design), the loop reads
/// v/v_c = K(kp·b·s + ki)/(s² + K·kp·s + K·ki), hence K·kp = p1 + p2, K·ki = p1·p2,
/// b = p1/(p1 + p2). Throws std::invalid_argument unless 0 < p1, p2 ≤ 1000 rad/s.
MotorGains motorGainsForPoles(const core::RobotGeometry& geometry,
                              const core::DynamicParameters& params, double p1, double p2);

/// Three TMC200-like speed loops driving core::RobotDynamics; see robot_plant.hpp.
class MotorDrivenPlant final : public RobotPlant {
 public:
  /// Throws std::invalid_argument unless 0 < dt ≤ 0.01 s, the gains are positive (ki ≥ 0,
  /// b in (0, 1]) and the stall torque is positive, all finite.
  MotorDrivenPlant(const core::RobotGeometry& geometry, const core::DynamicParameters& params,
                   const MotorGains& gains, double stall_torque, const Pose2& pose, double dt);

  void step(const Eigen::Vector3d& commanded_wheel_speeds) override;
  const core::RobotState& state() const override { return state_; }
  Eigen::Vector3d wheelSpeeds() const override;
  Eigen::Vector3d motorTorques() const override { return torques_; }
  void setPosition(const Vec2& position) override;
  void reset(const Pose2& pose) override;
  double dt() const override { return dt_; }
  const core::RobotGeometry& geometry() const override { return dynamics_.geometry(); }

  const MotorGains& gains() const { return gains_; }

 private:
  core::RobotDynamics dynamics_;
  MotorGains gains_;
  double stall_torque_;
  double dt_;
  Eigen::Matrix3d jacobian_;  // J_m: wheel speeds from robot velocity
  core::RobotState state_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torques_ = Eigen::Vector3d::Zero();
};

}  // namespace omni::field_sim

#pragma once
// Kinematics of the three-wheeled omnidirectional base (thesis ch. 3.3.1, 3.5.2).
//
// One wheel convention everywhere (ERRATA "Kinematics: one convention"): at θ = 0 the wheels
// roll along 30° (front right, q̇1), 150° (front left, q̇2) and 270° (back, q̇3) of the robot
// frame {M}, i.e. along δ, π − δ and −π/2. A wheel speed q̇_i is the wheel's linear speed
// (radius × angular speed) in m/s. Velocity triples are Eigen::Vector3d: robot frame
// v = (ẋ_m, ẏ_m, ω), world frame ẋ = (ẋ, ẏ, θ̇); wheel triples are (q̇1, q̇2, q̇3).

#include <Eigen/Core>

namespace omni::core {

/// The geometry and wheel limit of one robot base. The constructor validates every field; build
/// a new value rather than editing the fields of a validated one.
struct RobotGeometry {
  double wheel_distance;   ///< L_w [m]: distance of every wheel from the centre of mass R.
  double wheel_angle;      ///< δ [rad]: wheel orientation in {M}; 30° on the Attempto robots.
  double max_wheel_speed;  ///< q̇_m [m/s]: |q̇_i| ≤ q̇_m.

  /// Throws std::invalid_argument unless 0 < L_w ≤ 1 m, 0 < δ < π/2 and 0 < q̇_m ≤ 20 m/s
  /// (the upper bounds only catch unit mistakes such as millimetres or degrees).
  RobotGeometry(double wheel_distance, double wheel_angle, double max_wheel_speed);

  /// Field player (ch. 2, DESIGN §6): L_w = 0.195 m, δ = 30°, q̇_m = 1.9 m/s.
  static RobotGeometry fieldPlayer();
  /// Goalkeeper: as the field player but L_w = 0.21 m.
  static RobotGeometry goalkeeper();
};

/// Robot-frame inverse Jacobian J_m: q̇ = J_m v. Row i is (cos β_i, sin β_i, L_w) with β_i the
/// rolling direction of wheel i; (3.24) at θ = 0.
Eigen::Matrix3d robotInverseJacobian(const RobotGeometry& g);
/// World-frame inverse Jacobian of (3.24) at orientation θ: q̇ = J(θ) ẋ.
Eigen::Matrix3d worldInverseJacobian(const RobotGeometry& g, double theta);
/// Robot-frame forward Jacobian J_m⁻¹: v = J_m⁻¹ q̇; (3.3) at θ = 0.
Eigen::Matrix3d robotForwardJacobian(const RobotGeometry& g);
/// World-frame forward Jacobian of (3.3) at orientation θ: ẋ = J(θ)⁻¹ q̇.
Eigen::Matrix3d worldForwardJacobian(const RobotGeometry& g, double theta);

/// Wheel speeds for a robot-frame velocity (ẋ_m, ẏ_m, ω); (3.25) in Cartesian form.
Eigen::Vector3d inverseKinematicsRobot(const RobotGeometry& g, const Eigen::Vector3d& v_robot);
/// Wheel speeds for a world-frame velocity (ẋ, ẏ, θ̇) at orientation θ; (3.24).
Eigen::Vector3d inverseKinematicsWorld(const RobotGeometry& g, const Eigen::Vector3d& v_world,
                                       double theta);
/// Robot-frame velocity (ẋ_m, ẏ_m, ω) produced by wheel speeds q̇; (3.3) at θ = 0.
Eigen::Vector3d forwardKinematicsRobot(const RobotGeometry& g, const Eigen::Vector3d& wheel_speeds);
/// World-frame velocity (ẋ, ẏ, θ̇) produced by wheel speeds q̇ at orientation θ; (3.3).
Eigen::Vector3d forwardKinematicsWorld(const RobotGeometry& g, const Eigen::Vector3d& wheel_speeds,
                                       double theta);

/// The largest translation speed v_d ≥ 0 along robot-frame direction φ that, together with the
/// rotation ω, keeps every wheel within ±q̇_m: (3.26–3.28) solved exactly for v_d. Returns 0 when
/// the rotation alone saturates a wheel (L_w|ω| > q̇_m).
double maxTranslationSpeed(const RobotGeometry& g, double phi, double omega);

/// (3.32) with ERRATA's reading: 2(q̇_m − L_w|ω|)/√3 for δ = 30° (generally (q̇_m − L_w|ω|)/κ
/// with κ = min_φ max_i |cos(φ − β_i)|, which is cos δ at δ = 30°), clipped at 0. It is the
/// largest v_d for which some direction satisfies the symmetric bounds (3.29–3.31). At ω = 0
/// it is the robot's top speed, 2.19 m/s for the field player, reached (δ = 30°) along the
/// six directions perpendicular to one wheel's rolling direction, φ = 0°, 60°, …, 300°; no
/// direction allows more. With ω ≠ 0 it is conservative: the exact
/// maxTranslationSpeed() in a favourable direction is larger.
double topTranslationSpeed(const RobotGeometry& g, double omega);

}  // namespace omni::core

#pragma once
// Dynamic model of the three-wheeled base (thesis ch. 3.4.1, (3.6–3.18)), rewritten in
// ERRATA's wheel convention (wheels rolling along δ, π − δ, −π/2 of {M}; three_wheel.hpp).
//
// Two levels: the rigid body driven by wheel traction forces D_i ((3.6–3.13): the wrench is
// J_mᵀ D, the transpose of the inverse kinematics), and the body with the wheel drives (3.14),
// driven by the motor torques u_i, which is (3.16–3.18). This is the simulator's plant.
//
// In ERRATA's convention, at δ = 30°, (3.16–3.18) read (with (3.17)'s left side ÿ_m):
//   ẍ_m = a1 ẋ_m + a2 ẏ_m ω + √3 b1 (u1 − u2)
//   ÿ_m = a1 ẏ_m − a2 ẋ_m ω + b1 (u1 + u2 − 2u3)
//   ω̇   = a3 ω + b2 (u1 + u2 + u3)
// with the thesis' a1, a2, a3, b1, b2. The code keeps the matrix form
// (M + I_w/r² J_mᵀJ_m) v̇ = k_f/r J_mᵀu − c/r² J_mᵀJ_m v + m(ẏ_m ω, −ẋ_m ω, 0), which is that
// for δ = 30° and stays exact for other δ.

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "core/kinematics/three_wheel.hpp"

namespace omni::core {

/// Mass, inertia and drive parameters of (3.6–3.18). The thesis gives none of them except the
/// wheel size; attemptoDefaults() documents where each default comes from.
struct DynamicParameters {
  double mass;            ///< m [kg]
  double yaw_inertia;     ///< I_v [kg·m²] about the vertical axis through R
  double wheel_radius;    ///< r [m]
  double wheel_inertia;   ///< I_w [kg·m²]: wheel plus gear-reflected rotor, at the wheel axle
  double wheel_friction;  ///< c [N·m·s/rad]: viscous friction of one wheel assembly
  double drive_gain;      ///< k_f: wheel-axle torque per unit of input torque u_i

  /// Throws std::invalid_argument unless m, I_v, r, k_f are positive and finite and I_w, c are
  /// non-negative and finite.
  DynamicParameters(double mass, double yaw_inertia, double wheel_radius, double wheel_inertia,
                    double wheel_friction, double drive_gain);

  /// Plausible values for an Attempto-like ~30 kg MSL robot:
  /// m = 30 kg (typical MSL robot; thesis gives no mass);
  /// I_v = ½ m (0.25 m)² ≈ 0.94 kg·m² (uniform disc filling the 0.52 m MSL footprint);
  /// r = 0.04 m (thesis ch. 2: 80 mm Swedish wheels);
  /// k_f = 18 × 0.75 = 13.5 (thesis ch. 2: 18:1 GP 32 C gearbox; u_i is read as the motor
  /// shaft torque; 75 % is a typical planetary-gear efficiency);
  /// I_w = 1.2e-3 kg·m² (an RE 30 rotor of ≈ 34 g·cm² seen through 18², plus a ≈ 0.15 kg wheel);
  /// c = 0.005 N·m·s/rad (an assumption: an unpowered robot coasts with a ≈ 6.6 s time constant).
  static DynamicParameters attemptoDefaults();
};

/// Planar state: world pose (x, y, θ) and robot-frame velocity (ẋ_m, ẏ_m, ω).
struct RobotState {
  Pose2 pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// (3.11–3.13) body wrench (f_x, f_y, m_I) in {M} from the wheels' traction forces D_i (N,
/// along each wheel's rolling direction): J_mᵀ D, so D·q̇ = wrench·v (virtual power).
Eigen::Vector3d wrenchFromTraction(const RobotGeometry& g, const Eigen::Vector3d& traction);

/// (3.8–3.10) rigid-body acceleration (ẍ_m, ÿ_m, ω̇) in the rotating frame {M} for a wrench
/// (f_x, f_y, m_I): ẍ_m = f_x/m + ẏ_m ω, ÿ_m = f_y/m − ẋ_m ω, ω̇ = m_I/I_v.
Eigen::Vector3d rigidBodyAcceleration(double mass, double yaw_inertia,
                                      const Eigen::Vector3d& velocity,
                                      const Eigen::Vector3d& wrench);

/// The robot's dynamic model (3.6–3.18) with explicit RK4 integration, inputs held over a step.
class RobotDynamics {
 public:
  RobotDynamics(const RobotGeometry& geometry, const DynamicParameters& params);

  /// (3.16–3.18) v̇ for robot-frame velocity v and input torques u = (u1, u2, u3).
  Eigen::Vector3d acceleration(const Eigen::Vector3d& velocity,
                               const Eigen::Vector3d& torques) const;
  /// (3.14) solved for D: the traction forces the wheels transmit at velocity v under torques u.
  Eigen::Vector3d tractionForces(const Eigen::Vector3d& velocity,
                                 const Eigen::Vector3d& torques) const;
  /// Kinetic energy of body and wheels: ½m|v|² + ½I_v ω² + ½ I_w/r² |J_m v|².
  double kineticEnergy(const Eigen::Vector3d& velocity) const;

  /// One RK4 step of (3.2) and (3.16–3.18) with torques held; θ wrapped to (−π, π].
  /// Throws std::invalid_argument unless 0 < dt ≤ 1 s.
  RobotState step(const RobotState& state, const Eigen::Vector3d& torques, double dt) const;
  /// One RK4 step of the bare rigid body (3.2), (3.8–3.13) driven by traction forces held
  /// over the step (no wheel inertia or friction). Same dt range.
  RobotState stepWithTraction(const RobotState& state, const Eigen::Vector3d& traction,
                              double dt) const;

  const RobotGeometry& geometry() const { return geometry_; }
  const DynamicParameters& parameters() const { return params_; }

 private:
  RobotGeometry geometry_;
  DynamicParameters params_;
  Eigen::Matrix3d jacobian_;         // J_m
  Eigen::Matrix3d effective_mass_inverse_;  // (M + I_w/r² J_mᵀJ_m)⁻¹
};

}  // namespace omni::core

#pragma once
// The simulated robot's plant: what turns commanded wheel speeds into motion.
//
// Design choice. Two plants are available, selected by PlantConfig::kind:
//
// "dynamic" (the default): each wheel has its own motor controller, a PI speed loop on the
// motor torque as the TMC200 board runs one per channel, and the three torques drive the
// rigid-body model with wheel inertia and friction (3.16–3.18, core::RobotDynamics), integrated
// at the 1 ms substep. Each motor's torque is bounded by the DC motor's torque–speed line,
// ±stall torque falling linearly to 0 at the no-load speed q̇_m = 1.9 m/s, so an actual wheel
// speed cannot run past q̇_m the way a linear model can. The loop is a 2-DOF PI with set-point
// weight b, u = kp (b·q̇_c − q̇) + ki ∫(q̇_c − q̇): at δ = 30° the wheel-space dynamics decouple
// into the x, y and ω motions, each a SISO loop, and for a translation the gains place the
// closed-loop poles at p1 = 6.897 rad/s (the slow pole of (3.19)) and p2 = 30 rad/s with the
// set-point zero cancelling p2, so a forward step rises like the identified ẋ_m channel and
// the integrator makes any steady command exact. Why it is the default: it is a physical plant
// (per-wheel torque limits, wheel speeds bounded by the motor, load on one wheel shows up on
// that wheel), every steady command within the wheel limits is reached exactly, and it
// matches the identified forward channel closely: over a 1 m/s step the largest difference to
// (3.19) is 1.8 % of the step (tests/unit/field_sim measure it). Its lateral and rotational
// responses differ from (3.20)/(3.21) (largest differences 16 % and 37 % of the step): one set
// of per-wheel gains cannot reproduce three differently identified channels; the rotation
// mode is lighter, so it rises faster and without the ≈ 27 % overshoot of (3.21).
//
// "identified": core::ActuatorModel, the thesis-validated identified dynamics (3.19–3.21) at
// the substep (exact ZOH), maps the saturated wheel commands to actual robot velocities, which
// drive the kinematics (3.2). Use it to reproduce the thesis' closed-loop experiments. Its DC
// gains are 1.012/1.003/0.994 and it is linear: ω overshoots, and an actual wheel speed can
// exceed q̇_m briefly.
//
// Both plants take wheel commands already saturated at q̇_m (Fig. 3.10 order; the field
// simulation saturates). Collisions move a plant's pose (setPosition) but leave its velocity
// alone: a robot pushing against something spins its wheels (slips), and its odometry drifts
// as a real robot's does.

#include <memory>

#include <Eigen/Core>

#include "core/kinematics/dynamics.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "field_sim/field_config.hpp"

namespace omni::field_sim {

/// A robot plant advancing in fixed substeps of dt().
class RobotPlant {
 public:
  virtual ~RobotPlant() = default;

  /// Holds the commanded wheel speeds (already within ±q̇_m) for one substep.
  virtual void step(const Eigen::Vector3d& commanded_wheel_speeds) = 0;
  /// World pose and robot-frame velocity (ẋ_m, ẏ_m, ω) now.
  virtual const core::RobotState& state() const = 0;
  /// Actual wheel speeds now [m/s].
  virtual Eigen::Vector3d wheelSpeeds() const = 0;
  /// Motor torques of the last substep [N·m]; zero for plants without motors.
  virtual Eigen::Vector3d motorTorques() const { return Eigen::Vector3d::Zero(); }
  /// Moves the robot (collision correction); velocity and controller state stay.
  virtual void setPosition(const Vec2& position) = 0;
  /// Puts the robot at rest at `pose` (controller state cleared).
  virtual void reset(const Pose2& pose) = 0;

  virtual double dt() const = 0;
  virtual const core::RobotGeometry& geometry() const = 0;
};

/// The plant `config.kind` selects, at rest at `pose`, stepping at dt.
std::unique_ptr<RobotPlant> makePlant(const PlantConfig& config, const core::RobotGeometry& geometry,
                                      const Pose2& pose, double dt);

}  // namespace omni::field_sim

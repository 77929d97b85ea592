#pragma once
// Saturation allocation between translation and rotation (thesis ch. 3.5.2, (3.26–3.32)).
//
// The desired motion comes in as a robot-frame velocity (ẋ_m, ẏ_m, ω). The motion with
// priority is kept exactly whenever it is feasible on its own; the other one is reduced until
// every wheel satisfies |q̇_i| ≤ q̇_m. A command that already satisfies the limits is returned
// unchanged, whatever the priority.

#include <Eigen/Core>

#include "core/kinematics/three_wheel.hpp"

namespace omni::core {

/// Which motion keeps its desired value when the wheels saturate (ch. 3.5.2: translation to
/// block a rolling ball, rotation to catch the ball or prepare a shot).
enum class MotionPriority { kTranslation, kRotation };

/// The interval [l_b, u_b] of rotation speeds ω [rad/s] compatible with a translation. Empty
/// (lower > upper) when the translation alone saturates a wheel.
struct OmegaBounds {
  double lower;
  double upper;
  bool empty() const { return !(lower <= upper); }
};

/// Translation priority: the bounds l_b = max_i l_b,i / L_w and u_b = min_i u_b,i / L_w of
/// ch. 3.5.2, with l_b,i = −q̇_m − t_i and u_b,i = q̇_m − t_i, t_i the translation part of wheel
/// i for the robot-frame translation (ẋ_m, ẏ_m).
OmegaBounds omegaBoundsForTranslation(const RobotGeometry& g, const Eigen::Vector2d& v_robot);

/// The result of the allocation.
struct AllocatedCommand {
  Eigen::Vector3d velocity;   ///< robot-frame (ẋ_m, ẏ_m, ω) whose wheel speeds are within ±q̇_m
  bool saturated;             ///< true iff velocity differs from the desired command
  bool priority_reduced;      ///< true iff even the priority motion could not be kept
};

/// Allocates a desired robot-frame velocity (ẋ_m, ẏ_m, ω) to the wheel limits.
///
/// Translation priority: the translation is kept and ω is clipped into omegaBoundsForTranslation.
/// If the translation alone is infeasible it is scaled down along its direction to
/// maxTranslationSpeed(φ, 0) and ω is set to 0 (priority_reduced).
///
/// Rotation priority: ω is kept and the translation speed v_d is reduced, along its direction
/// φ, to maxTranslationSpeed(φ, ω) — the exact solution of (3.26–3.28). The thesis' (3.29–3.31)
/// bound every wheel symmetrically by q̇_m − L_w|ω|, a subset of this set that would also cut
/// commands that do not saturate; (3.32) (topTranslationSpeed) is its direction-free summary.
/// If |L_w ω| > q̇_m, ω is clipped to ±q̇_m/L_w and the translation becomes 0 (priority_reduced).
///
/// A command with a non-finite component yields zero velocity (saturated, priority_reduced).
AllocatedCommand allocateSaturation(const RobotGeometry& g, const Eigen::Vector3d& desired,
                                    MotionPriority priority);

}  // namespace omni::core

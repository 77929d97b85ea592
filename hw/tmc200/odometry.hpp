#pragma once
// Odometry from the board's wheel speeds: robot-frame velocity by forward kinematics (3.3),
// and the pose increment it produces over one feedback interval.

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "core/kinematics/three_wheel.hpp"

namespace omni::hw::tmc200 {

/// The motion of a body moving at constant robot-frame velocity (ẋ_m, ẏ_m, ω) for dt seconds,
/// as a pose in the frame it started from: the exact arc (SE(2) exponential), not the
/// straight-line step, so a spinning robot's increments do not drift outward. dt ≤ 0 or a
/// non-finite input gives the identity.
core::Pose2 poseIncrement(const Eigen::Vector3d& robot_velocity, double dt);

/// Pose increment of the robot whose wheels turned at `wheel_speeds` [m/s] for dt seconds:
/// forward kinematics (3.3) at θ = 0, then poseIncrement().
core::Pose2 wheelOdometryIncrement(const core::RobotGeometry& geometry,
                                   const Eigen::Vector3d& wheel_speeds, double dt);

}  // namespace omni::hw::tmc200

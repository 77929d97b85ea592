#pragma once
// From a drive command to wheel set points: validation, saturation allocation (thesis ch.
// 3.5.2) and the inverse kinematics (3.25).

#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/kinematics/saturation.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "msg/drive_command.h"

namespace omni::robot_server {

/// The bounds a drive command must respect; anything beyond is a broken sender, not a wish to
/// be clipped.
struct DriveCommandLimits {
  double max_speed = 5.0;   ///< |(vx, vy)| [m/s]
  double max_omega = 20.0;  ///< |omega| [rad/s]
};

/// Why `cmd` must not reach the motors (non-finite or out-of-range velocity, kick strength
/// beyond KICK_MAX, negative stamp, another robot's number), or nothing when it is valid.
std::optional<std::string> checkDriveCommand(const msg::DriveCommand& cmd, int robot,
                                             const DriveCommandLimits& limits = {});

/// The wheel speeds for one command.
struct WheelSetpoints {
  Eigen::Vector3d wheels = Eigen::Vector3d::Zero();  ///< [m/s], each within ±max_wheel_speed
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< the robot-frame velocity they produce
  bool saturated = false;  ///< the allocation had to reduce the command
};

/// Saturation allocation of the robot-frame velocity (vx, vy, omega) with `priority`, then the
/// inverse kinematics. The wheels are clamped to ±max_wheel_speed as a last guard against
/// rounding; a non-finite input gives zero wheels.
WheelSetpoints wheelSetpoints(const core::RobotGeometry& geometry, core::MotionPriority priority,
                              const Eigen::Vector3d& velocity);

}  // namespace omni::robot_server

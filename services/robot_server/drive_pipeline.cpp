#include "robot_server/drive_pipeline.hpp"

#include <cmath>

#include "msg/basic_types.h"

namespace omni::robot_server {

std::optional<std::string> checkDriveCommand(const msg::DriveCommand& cmd, int robot,
                                             const DriveCommandLimits& limits) {
  if (cmd.robot() != robot) {
    return "drive command for robot " + std::to_string(cmd.robot()) + ", this is robot " +
           std::to_string(robot);
  }
  if (cmd.stamp_ns() < 0) return "negative stamp " + std::to_string(cmd.stamp_ns());
  if (!std::isfinite(cmd.vx()) || !std::isfinite(cmd.vy()) || !std::isfinite(cmd.omega())) {
    return "non-finite velocity";
  }
  const double speed = std::hypot(cmd.vx(), cmd.vy());
  if (speed > limits.max_speed) {
    return "speed " + std::to_string(speed) + " m/s beyond " + std::to_string(limits.max_speed);
  }
  if (std::abs(cmd.omega()) > limits.max_omega) {
    return "omega " + std::to_string(cmd.omega()) + " rad/s beyond " +
           std::to_string(limits.max_omega);
  }
  if (cmd.kick_strength() > msg::KICK_MAX) {
    return "kick strength " + std::to_string(cmd.kick_strength()) + " beyond " +
           std::to_string(msg::KICK_MAX);
  }
  return std::nullopt;
}

WheelSetpoints wheelSetpoints(const core::RobotGeometry& geometry, core::MotionPriority priority,
                              const Eigen::Vector3d& velocity) {
  WheelSetpoints out;
  if (!velocity.allFinite()) {
    out.saturated = true;
    return out;
  }
  const core::AllocatedCommand allocated = core::allocateSaturation(geometry, velocity, priority);
  out.velocity = allocated.velocity;
  out.saturated = allocated.saturated;
  out.wheels = core::inverseKinematicsRobot(geometry, allocated.velocity)
                   .cwiseMax(-geometry.max_wheel_speed)
                   .cwiseMin(geometry.max_wheel_speed);
  if (!out.wheels.allFinite()) {
    out.wheels.setZero();
    out.velocity.setZero();
    out.saturated = true;
  }
  return out;
}

}  // namespace omni::robot_server

#pragma once
// The robot as core models it, for the closed-loop tests: the identified actuator dynamics
// (3.19–3.21) at 1 ms on the command held for the 20 ms cycle, the wheel limit, and the
// kinematics (3.2) integrated into the true pose.

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "core/kinematics/actuator.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "msg/drive_command.h"

namespace omni::tactics {

class RobotPlant {
 public:
  explicit RobotPlant(const core::Pose2& start)
      : geometry_(core::RobotGeometry::fieldPlayer()), actuator_(geometry_, 0.001), pose_(start) {}

  /// Holds `command` for one 20 ms cycle.
  void drive(const msg::DriveCommand& command) {
    const Eigen::Vector3d wheels = core::inverseKinematicsRobot(
        geometry_, Eigen::Vector3d(command.vx(), command.vy(), command.omega()));
    for (int i = 0; i < 20; ++i) {
      const Eigen::Vector3d actual =
          core::saturateWheels(actuator_.step(wheels), geometry_.max_wheel_speed);
      const Eigen::Vector3d v = core::forwardKinematicsRobot(geometry_, actual);
      const core::Vec2 world = core::robotToWorldVelocity(v.head<2>(), pose_.theta);
      pose_.x += world.x() * 0.001;
      pose_.y += world.y() * 0.001;
      pose_.theta = core::wrapAngle(pose_.theta + v.z() * 0.001);
    }
  }
  const core::Pose2& pose() const { return pose_; }

 private:
  core::RobotGeometry geometry_;
  core::ActuatorModel actuator_;
  core::Pose2 pose_;
};

}  // namespace omni::tactics

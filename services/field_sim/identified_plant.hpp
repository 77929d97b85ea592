#pragma once
// The "identified" plant: the thesis' identified actuator dynamics (3.19–3.21) driving the
// kinematics (3.2). robot_plant.hpp explains when to use it.

#include "core/kinematics/actuator.hpp"
#include "field_sim/robot_plant.hpp"

namespace omni::field_sim {

/// core::ActuatorModel at the substep, its actual velocity integrated into the pose.
class IdentifiedPlant final : public RobotPlant {
 public:
  /// Throws std::invalid_argument unless 0 < dt ≤ 0.01 s.
  IdentifiedPlant(const core::RobotGeometry& geometry, const Pose2& pose, double dt);

  void step(const Eigen::Vector3d& commanded_wheel_speeds) override;
  const core::RobotState& state() const override { return state_; }
  Eigen::Vector3d wheelSpeeds() const override { return actuators_.wheelSpeeds(); }
  void setPosition(const Vec2& position) override;
  void reset(const Pose2& pose) override;
  double dt() const override { return actuators_.dt(); }
  const core::RobotGeometry& geometry() const override { return actuators_.geometry(); }

 private:
  core::ActuatorModel actuators_;
  core::RobotState state_;
};

}  // namespace omni::field_sim

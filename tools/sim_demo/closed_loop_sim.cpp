#include "closed_loop_sim.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/geometry/pose2.hpp"

namespace omni::tools {

ClosedLoopSim::ClosedLoopSim(std::shared_ptr<const core::Path> path,
                             const core::RobotGeometry& geometry, const ClosedLoopConfig& config)
    : path_(std::move(path)),
      geometry_(geometry),
      config_(config),
      follower_(path_, config.start, geometry, config.follower),
      actuator_(geometry, config.control_period / std::max(1, config.plant_substeps)),
      pose_(config.start) {
  if (!(config.control_period > 0.0) || config.plant_substeps < 1) {
    throw std::invalid_argument("ClosedLoopSim: control_period must be > 0 and plant_substeps >= 1");
  }
}

CycleRecord ClosedLoopSim::step() {
  const double dt = config_.control_period;
  const core::PathFollowerOutput out = follower_.step(pose_, velocity_robot_.z(), dt);

  CycleRecord rec;
  rec.time = time_;
  rec.pose = pose_;
  const core::PathProjection truth = path_->project(pose_.position(), truth_hint_);
  truth_hint_ = truth.point.s;
  rec.distance_error = truth.signed_distance;
  rec.orientation_error = core::angleDiff(out.orientation_reference.angle, pose_.theta);
  rec.s_dot = out.s_dot;
  rec.saturated = out.rotation.saturated || out.translation_reduced;
  // The allocation already keeps the wheels within q̇_m; the clip is the motor board's guard.
  rec.commanded_wheels = core::saturateWheels(core::inverseKinematicsRobot(geometry_, out.command),
                                              geometry_.max_wheel_speed);

  // Plant: actuator dynamics on the held command, then the kinematic model (3.2).
  const double h = dt / config_.plant_substeps;
  for (int i = 0; i < config_.plant_substeps; ++i) {
    // The linear model overshoots (ω channel ≈ 26 %), but a motor cannot turn faster than its
    // no-load speed: the physical wheel limit also bounds the actual speeds.
    const Eigen::Vector3d wheels =
        core::saturateWheels(actuator_.step(rec.commanded_wheels), geometry_.max_wheel_speed);
    rec.actual_wheels = wheels;
    velocity_robot_ = core::forwardKinematicsRobot(geometry_, wheels);
    const core::Vec2 v_world =
        core::robotToWorldVelocity(velocity_robot_.head<2>(), pose_.theta);
    pose_.x += v_world.x() * h;
    pose_.y += v_world.y() * h;
    pose_.theta = core::wrapAngle(pose_.theta + velocity_robot_.z() * h);
  }
  ++cycle_;
  time_ = cycle_ * dt;

  metrics_.add(rec.distance_error, rec.orientation_error, rec.actual_wheels.cwiseAbs().maxCoeff(),
               rec.saturated);
  return rec;
}

}  // namespace omni::tools

#include "core/control/path_follower.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace omni::core {

PathFollower::PathFollower(std::shared_ptr<const Path> path, const Pose2& start,
                           const RobotGeometry& geometry, const PathFollowerParams& params)
    : geometry_(geometry),
      params_(params),
      projection_(params.orthogonal_projection),
      rotation_(params.rotation),
      curvature_law_(params.curvature_orientation) {
  if (!std::isfinite(params.constant_orientation)) {
    throw std::invalid_argument("PathFollowerParams: constant_orientation must be finite");
  }
  reset(std::move(path), start);
}

void PathFollower::reset(std::shared_ptr<const Path> path, const Pose2& start) {
  if (!path) throw std::invalid_argument("PathFollower: path must not be null");
  path_ = std::move(path);
  hint_.reset();
  virtual_vehicle_.reset();
  if (params_.method == TranslationMethod::kVirtualVehicle) {
    virtual_vehicle_.emplace(path_, start.position(), params_.virtual_vehicle);
  }
}

PathFollowerOutput PathFollower::step(const Pose2& pose, double measured_omega, double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("PathFollower::step: dt must be finite and >= 0");
  }
  PathFollowerOutput out;
  double desired_speed = 0.0;
  if (virtual_vehicle_) {
    const VirtualVehicleOutput vv = virtual_vehicle_->step(pose.position(), dt);
    out.world_translation = vv.u();
    out.s = vv.s;
    out.s_dot = vv.s_dot;
    out.lateral_error = vv.y_e;
    out.along_error = vv.x_e;
    out.lyapunov = vv.lyapunov;
    desired_speed = params_.virtual_vehicle.desired_speed;
  } else {
    const OrthogonalProjectionOutput op = projection_.compute(pose.position(), *path_, hint_);
    hint_ = op.s;
    out.world_translation = op.u();
    out.s = op.s;
    out.s_dot = op.s_dot;
    out.lateral_error = op.x_n;
    out.lyapunov = op.lyapunov;
    desired_speed = params_.orthogonal_projection.desired_speed;
  }

  out.orientation_reference =
      params_.orientation == OrientationMode::kConstant
          ? constantOrientation(params_.constant_orientation)
          : curvature_law_.evaluate(*path_, out.s, out.s_dot, desired_speed);

  // The compensator C = G⁻¹ of (3.4): world-frame inputs → robot frame at the measured θ.
  const Vec2 v_robot = worldToRobotVelocity(out.world_translation, pose.theta);
  out.omega_bounds = omegaBoundsForTranslation(geometry_, v_robot);
  out.rotation = rotation_.compute({.theta = pose.theta,
                                    .theta_desired = out.orientation_reference.angle,
                                    .theta_desired_rate = out.orientation_reference.rate,
                                    .measured_rate = measured_omega,
                                    .lower_bound = out.omega_bounds.lower,
                                    .upper_bound = out.omega_bounds.upper});
  const AllocatedCommand allocated = allocateSaturation(
      geometry_, {v_robot.x(), v_robot.y(), out.rotation.omega}, MotionPriority::kTranslation);
  out.command = allocated.velocity;
  out.translation_reduced = allocated.priority_reduced;
  return out;
}

}  // namespace omni::core

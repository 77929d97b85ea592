#include "tactics/play/motion.hpp"

#include <algorithm>
#include <cmath>

#include "core/kinematics/actuator.hpp"
#include "core/kinematics/saturation.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "tactics/tactics.hpp"

namespace omni::tactics::play {
namespace {

core::RotationPdParams pdParams(const PlayParams& p) {
  core::RotationPdParams r;
  r.k1 = p.rotation_k1;
  r.k2 = p.rotation_k2;
  r.enforce_stability_condition = false;  // the config checks k2 against ch. 4.3's bound
  return r;
}

Vec2 finiteOrZero(const Vec2& v) { return v.allFinite() ? v : Vec2::Zero(); }
double finiteOrZero(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

Vec2 fenced(const FieldDims& field, const Vec2& p, const Vec2& v, double acceleration) {
  Vec2 out = v;
  const double half[2] = {field.length / 2.0, field.width / 2.0};
  for (int axis = 0; axis < 2; ++axis) {
    const double outward = p[axis] >= 0.0 ? 1.0 : -1.0;
    const double room = std::max(half[axis] + kFenceBeyond - std::abs(p[axis]), 0.0);
    const double limit = std::sqrt(acceleration * room);  // braking at a/2: room for the lag
    if (out[axis] * outward > limit) out[axis] = outward * limit;
  }
  return out;
}

Vec2 rampVector(const Vec2& previous, const Vec2& desired, double max_step) {
  const Vec2 change = desired - previous;
  const double n = change.norm();
  if (n <= max_step) return desired;
  return previous + change * (max_step / n);
}

double rampScalar(double previous, double desired, double max_step) {
  return previous + std::clamp(desired - previous, -max_step, max_step);
}

Motion::Motion(const PlayParams& params) : params_(params), pd_(pdParams(params)) {}

double Motion::headingRate(const core::Pose2& pose, double measured_omega, double heading,
                           double heading_rate) const {
  const core::RotationPdOutput out = pd_.compute({.theta = pose.theta,
                                                  .theta_desired = heading,
                                                  .theta_desired_rate = heading_rate,
                                                  .measured_rate = measured_omega});
  return std::clamp(finiteOrZero(out.omega), -kMaxTurnRate, kMaxTurnRate);
}

MotionCommand Motion::command(const core::Pose2& pose, const Vec2& v_world, double omega,
                              double acceleration, double dt) const {
  return finish(pose, v_world, omega, acceleration, params_.max_angular_acceleration, dt);
}

MotionCommand Motion::goVia(const core::Pose2& pose, double measured_omega, const Vec2& waypoint,
                            double remaining, double heading, double max_speed, double dt) const {
  const Vec2 to = waypoint - pose.position();
  const double d = to.norm();
  const double total = d + std::max(remaining, 0.0);
  const double speed = std::min({max_speed, params_.max_speed, params_.position_gain * total,
                                 std::sqrt(2.0 * params_.max_acceleration * total)});
  const Vec2 v = d > 1e-6 ? Vec2(to / d * speed) : Vec2::Zero();
  return command(pose, v, headingRate(pose, measured_omega, heading), params_.max_acceleration,
                 dt);
}

MotionCommand Motion::goTo(const core::Pose2& pose, double measured_omega, const Vec2& target,
                           double heading, double max_speed, double dt) const {
  return goVia(pose, measured_omega, target, 0.0, heading, max_speed, dt);
}

MotionCommand Motion::stop(const core::Pose2& pose, double dt) const {
  return finish(pose, Vec2::Zero(), 0.0, params_.stop_deceleration,
                params_.stop_angular_deceleration, dt);
}

void Motion::commit(const MotionCommand& sent) {
  last_v_ = sent.world.allFinite() ? sent.world : Vec2::Zero();
  last_omega_ = finiteOrZero(sent.velocity.z());
}

void Motion::reset() {
  last_v_.setZero();
  last_omega_ = 0.0;
}

MotionCommand Motion::finish(const core::Pose2& pose, const Vec2& v_world, double omega, double a,
                             double alpha, double dt) const {
  const double step = std::clamp(finiteOrZero(dt), 0.0, kMaxStepS);
  const Vec2 wanted =
      pose.position().allFinite()
          ? fenced(params_.field, pose.position(), finiteOrZero(v_world), a)
          : Vec2::Zero();
  const Vec2 v = rampVector(last_v_, wanted, a * step);
  const double w = rampScalar(last_omega_, finiteOrZero(omega), alpha * step);
  const Vec2 v_robot = core::worldToRobotVelocity(v, pose.theta);
  const core::AllocatedCommand alloc = core::allocateSaturation(
      params_.geometry, Eigen::Vector3d(v_robot.x(), v_robot.y(), w),
      core::MotionPriority::kTranslation);
  MotionCommand out;
  out.velocity = alloc.velocity;
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(params_.geometry, out.velocity);
  if (!out.velocity.allFinite() ||
      !core::wheelsWithinLimit(wheels, params_.geometry.max_wheel_speed, kWheelTolerance)) {
    out.velocity.setZero();
    out.unsafe = true;
  }
  out.world = core::robotToWorldVelocity(out.velocity.head<2>(), pose.theta);
  return out;
}

}  // namespace omni::tactics::play

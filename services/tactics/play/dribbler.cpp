#include "tactics/play/dribbler.hpp"

#include <algorithm>
#include <cmath>

#include "core/paths/line_circle.hpp"
#include "core/paths/polyline_path.hpp"

namespace omni::tactics::play {
namespace {

core::OrthogonalProjectionParams opParams(const PlayParams& p) {
  core::OrthogonalProjectionParams o;
  o.gain = p.dribble_path_gain;
  o.desired_speed = p.dribble_speed;
  return o;
}

std::shared_ptr<const core::Path> makePath(const Route& route, const Vec2& from, const Vec2& to) {
  std::vector<Vec2> points = route.cells.size() >= 2 ? route.cells : route.waypoints;
  try {
    if (points.size() >= 3) return std::make_shared<core::PolylinePath>(points);
  } catch (const std::invalid_argument&) {
    // fewer than two distinct points: the straight segment below
  }
  if ((to - from).norm() < 1e-3) return nullptr;
  return std::make_shared<core::LinePath>(from, to);
}

}  // namespace

Dribbler::Dribbler(const PlayParams& params)
    : params_(params),
      e_(params.ball_distance),
      op_(opParams(params)),
      orientation_(params.dribble_orientation_gain) {}

void Dribbler::reset() {
  path_.reset();
  hint_.reset();
}

DribbleStep Dribbler::dribble(const Situation& s, const Vec2& target, Navigator& navigator,
                              const Motion& motion) {
  DribbleStep out;
  const Vec2 e = e_.position(s.pose);
  bool replan = !path_ || (target - path_target_).norm() > kReplanDistance ||
                s.stamp_ns - planned_ns_ >= kReplanPeriodNs;
  if (path_ && !replan) {
    const core::PathProjection q = path_->project(e, hint_);
    replan = std::abs(q.signed_distance) > kReplanDeviation;
  }
  if (replan) {
    const Route route = navigator.route(e, target, s.obstacles);
    path_ = makePath(route, e, target);
    hint_.reset();
    path_target_ = target;
    planned_ns_ = s.stamp_ns;
    planned_ = route.planned;
  }
  out.planned = planned_;
  const double to_go_direct = (target - e).norm();
  if (!path_ || to_go_direct < 0.1) {
    out.arrived = true;
    const double omega = motion.headingRate(s.pose, s.measured_omega, s.pose.theta);
    out.command = motion.command(s.pose, Vec2::Zero(), omega, params_.dribble_acceleration, s.dt);
    out.path_heading = s.pose.theta;
    return out;
  }
  const core::OrthogonalProjectionOutput op = op_.compute(e, *path_, hint_);
  hint_ = op.s;
  const double remaining = std::max(path_->length() - op.s, 0.0);
  const double speed = std::min(params_.dribble_speed,
                                std::sqrt(2.0 * params_.dribble_acceleration * remaining));
  const Vec2 u_e = op.u() * (speed / params_.dribble_speed);
  // (7.23) θ_d = θ_P + k_θ·c·v_d² at Q.
  const double heading = orientation_.desiredOrientation(op.theta_p, op.curvature, speed);
  const double omega = motion.headingRate(s.pose, s.measured_omega, heading);
  const Vec2 v_robot = e_.robotVelocity(s.pose.theta, u_e, omega);
  out.command = motion.command(s.pose, v_robot, omega, params_.dribble_acceleration, s.dt);
  out.path_heading = op.theta_p;
  return out;
}

MotionCommand Dribbler::aim(const Situation& s, double heading, const Motion& motion) {
  const double omega = std::clamp(motion.headingRate(s.pose, s.measured_omega, heading),
                                  -kAimTurnRate, kAimTurnRate);
  const Vec2 u_e = core::unitVector(s.pose.theta) * kAimPush;
  const Vec2 v_robot = e_.robotVelocity(s.pose.theta, u_e, omega);
  return motion.command(s.pose, v_robot, omega, params_.dribble_acceleration, s.dt);
}

}  // namespace omni::tactics::play

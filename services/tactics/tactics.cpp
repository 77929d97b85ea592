#include "tactics/tactics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/kinematics/actuator.hpp"

namespace omni::tactics {
namespace {

bool finite(const msg::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool unitInterval(double c) { return c >= 0.0 && c <= 1.0; }

std::shared_ptr<const core::Path> requirePath(std::shared_ptr<const core::Path> path) {
  if (!path) throw std::invalid_argument("Tactics: no path");
  return path;
}

}  // namespace

Tactics::Tactics(TacticsParams params, frame::HealthStats& health)
    : params_(std::move(params)),
      health_(health),
      follower_(requirePath(params_.path), core::Pose2{}, params_.geometry, params_.follower),
      hold_(params_.follower.rotation) {
  if (params_.team < 0 || params_.team > 1) {
    throw std::invalid_argument("Tactics: team must be 0 or 1");
  }
  if (params_.robot < 1 || params_.robot > 8) {
    throw std::invalid_argument("Tactics: robot must be in 1..8");
  }
  if (params_.intent_period_ns < 0) {
    throw std::invalid_argument("Tactics: intent period must be >= 0");
  }
  // Ipopt is set up here, before any world model: the first answers must be quick (below).
  if (params_.nmpc) nmpc_.emplace(params_.path, core::Pose2{}, *params_.nmpc, params_.follower);
}

std::optional<std::string> Tactics::check(const msg::WorldModel& w) const {
  if (w.team() != params_.team || w.robot() != params_.robot) {
    return "world model of team " + std::to_string(w.team()) + " robot " +
           std::to_string(w.robot());
  }
  const msg::Pose2D& p = w.pose().pose();
  if (!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.theta()))) {
    return std::string("pose not finite");
  }
  for (const double c : w.pose().covariance()) {
    if (!std::isfinite(c)) return std::string("pose covariance not finite");
  }
  const msg::BallEstimate& b = w.ball();
  if (b.valid() &&
      !(finite(b.position()) && finite(b.velocity()) && unitInterval(b.confidence()))) {
    return std::string("ball estimate not finite or confidence outside [0, 1]");
  }
  for (const msg::ObstacleEstimate& o : w.obstacles()) {
    if (!(finite(o.position()) && finite(o.velocity()) && std::isfinite(o.radius()) &&
          o.radius() >= 0.0 && unitInterval(o.confidence()))) {
      return std::string("obstacle estimate invalid");
    }
  }
  if (started_ && w.stamp_ns() <= last_stamp_ns_) {
    return "stamp " + std::to_string(w.stamp_ns()) + " ns not after " +
           std::to_string(last_stamp_ns_) + " ns";
  }
  return std::nullopt;
}

bool Tactics::reachedEnd(const core::Pose2& pose, double s) const {
  const core::Path& path = *params_.path;
  if (path.closed() || s < path.length() - kEndTolerance) return false;
  const core::PathPoint end = path.at(path.length());
  return (pose.position() - end.position).dot(core::unitVector(end.heading)) >= 0.0;
}

Eigen::Vector3d Tactics::holdOrientation(const core::Pose2& pose, double measured_omega,
                                         double desired) const {
  const core::OmegaBounds bounds =
      core::omegaBoundsForTranslation(params_.geometry, core::Vec2::Zero());
  const core::RotationPdOutput pd = hold_.compute({.theta = pose.theta,
                                                   .theta_desired = desired,
                                                   .theta_desired_rate = 0.0,
                                                   .measured_rate = measured_omega,
                                                   .lower_bound = bounds.lower,
                                                   .upper_bound = bounds.upper});
  return {0.0, 0.0, pd.omega};
}

void Tactics::countNmpc(const core::NmpcFollowerOutput& o) {
  if (o.status == core::NmpcStatus::kSkipped) {
    health_.count(kNmpcSkipped);
    return;
  }
  health_.count(kNmpcSolves);
  if (o.fallback) {
    health_.count(kNmpcFallbacks);
    health_.count(o.status == core::NmpcStatus::kTimeOut ? kNmpcTimeouts : kNmpcFailures);
  }
  const core::SolveTimeStats& times = nmpc_->solveTimes();
  if (times.count() % kNmpcFigureEvery == 1) {
    health_.setValue(kNmpcSolveMsMedian, times.median());
    health_.setValue(kNmpcSolveMsP99, times.p99());
    health_.setValue(kNmpcSolveMsMax, times.max());
  }
  const auto us = static_cast<std::uint64_t>(std::max(0.0, o.solve_ms * 1e3));
  if (us > solve_max_us_) {
    health_.count(kNmpcSolveMaxUs, us - solve_max_us_);
    solve_max_us_ = us;
  }
}

TacticsOutput Tactics::step(const msg::WorldModel& world) {
  TacticsOutput out;
  if (auto problem = check(world)) {
    health_.count(frame::kInvalidMessages);
    out.rejected = std::move(problem);
    return out;
  }
  const msg::Pose2D& p = world.pose().pose();
  const core::Pose2 pose{p.x(), p.y(), p.theta()};
  double measured_omega = 0.0;
  double step_s = 0.0;
  bool solve = started_;  // the NMPC solves unless this is the first model or after a gap
  if (started_) {
    const double dt = static_cast<double>(world.stamp_ns() - last_stamp_ns_) / 1e9;
    solve = dt <= kNmpcCatchUpGapS;
    measured_omega = core::angleDiff(pose.theta, last_pose_.theta) / dt;
    step_s = std::min(dt, kMaxStepS);
  } else {
    follower_.reset(params_.path, pose);
    if (nmpc_) nmpc_->reset(params_.path, pose);
    started_ = true;
  }
  last_stamp_ns_ = world.stamp_ns();
  last_pose_ = pose;

  core::PathFollowerOutput follow;
  Eigen::Vector3d path_command;
  if (nmpc_) {
    const core::NmpcFollowerOutput o = nmpc_->step(pose, measured_omega, step_s, solve);
    follow = o.nonlinear;
    follow.s = o.s;
    path_command = o.command;
    countNmpc(o);
  } else {
    follow = follower_.step(pose, measured_omega, step_s);
    path_command = follow.command;
  }
  if (!arrived_ && reachedEnd(pose, follow.s)) arrived_ = true;
  Eigen::Vector3d command =
      arrived_ ? holdOrientation(pose, measured_omega, follow.orientation_reference.angle)
               : path_command;
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(params_.geometry, command);
  if (!command.allFinite() ||
      !core::wheelsWithinLimit(wheels, params_.geometry.max_wheel_speed, kWheelTolerance)) {
    health_.count(kUnsafeCommands);
    out.rejected = "path follower command outside the wheel limit; sending zero";
    command.setZero();
  }

  msg::DriveCommand drive;
  drive.robot(static_cast<std::uint8_t>(params_.robot));
  drive.seq(++seq_);
  drive.stamp_ns(world.stamp_ns());
  drive.vx(command.x());
  drive.vy(command.y());
  drive.omega(command.z());
  drive.kick_strength(msg::KICK_NONE);
  out.drive = drive;

  if (!last_intent_ns_ || world.stamp_ns() - *last_intent_ns_ >= params_.intent_period_ns) {
    last_intent_ns_ = world.stamp_ns();
    const core::Vec2 target = params_.path->at(follow.s).position;
    msg::Vec2 t;
    t.x(target.x());
    t.y(target.y());
    msg::TeamIntent intent;
    intent.robot(static_cast<std::uint8_t>(params_.robot));
    intent.stamp_ns(world.stamp_ns());
    intent.role(msg::ROLE_NONE);
    intent.intention(msg::INTENTION_MOVE);
    intent.target(t);
    out.intent = intent;
  }
  return out;
}

}  // namespace omni::tactics

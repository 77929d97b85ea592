#include "tactics/play/goalkeeper.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace omni::tactics::play {
namespace {

constexpr std::int64_t kKickCooldownNs = 1'000'000'000;

double lineX(const Side& side) { return side.ownGoal().x() + side.sign * kLineOffset; }
double postY(const Side& side) { return side.field.goal_width / 2.0 - 0.15; }

// `heading` limited to kMaxHeadingOffField either side of the direction into the field.
double fieldwards(const Side& side, double heading) {
  const double into = side.sign > 0.0 ? 0.0 : std::numbers::pi;
  return core::wrapAngle(into + std::clamp(core::angleDiff(heading, into), -kMaxHeadingOffField,
                                           kMaxHeadingOffField));
}

}  // namespace

Goalkeeper::Goalkeeper(const PlayParams& params) : params_(params) {}

Vec2 Goalkeeper::guardPoint(const Side& side, const Vec2& ball) const {
  const Vec2 goal = side.ownGoal();
  const double x = lineX(side);
  const Vec2 d = ball - goal;
  double y = 0.0;
  if (side.sign * d.x() > 1e-3) y = goal.y() + d.y() * (x - goal.x()) / d.x();
  else y = ball.y() >= 0.0 ? postY(side) : -postY(side);
  return {x, std::clamp(y, -postY(side), postY(side))};
}

std::optional<Vec2> Goalkeeper::interceptPoint(const Side& side, const BallView& ball) const {
  const double vx = ball.velocity.x();
  if (ball.velocity.norm() < kInterceptSpeed || side.sign * vx >= -1e-3) return std::nullopt;
  const double x = lineX(side);
  const double t = (x - ball.position.x()) / vx;
  if (t < 0.0) return std::nullopt;
  const double y = ball.position.y() + ball.velocity.y() * t;
  if (std::abs(y) > side.field.goal_width / 2.0 + kPostMargin) return std::nullopt;
  return Vec2(x, std::clamp(y, -postY(side), postY(side)));
}

BehaviourOutput Goalkeeper::step(const Situation& s, const Motion& motion) {
  BehaviourOutput out;
  const Side& side = s.side;
  const double facing_field = side.sign > 0.0 ? 0.0 : std::numbers::pi;
  if (!s.ball.valid) {
    rule_ = KeeperRule::kNoBall;
    out.target = {lineX(side), 0.0};
    out.command = motion.goTo(s.pose, s.measured_omega, out.target, facing_field, params_.max_speed,
                              s.dt);
    out.intention = msg::INTENTION_MOVE;
    return out;
  }
  const Vec2 ball = s.ball.position;
  if (const auto p = interceptPoint(side, s.ball)) {
    rule_ = KeeperRule::kIntercept;
    out.target = *p;
    out.command = motion.goTo(s.pose, s.measured_omega, *p,
                              fieldwards(side, headingTo(s.pose.position(), ball)),
                              params_.max_speed, s.dt);
    out.intention = msg::INTENTION_BLOCK;
    return out;
  }
  const bool in_area = side.depthFromOwnGoal(ball) < side.field.penalty_area_depth &&
                       std::abs(ball.y()) < side.field.penalty_area_width / 2.0;
  const bool in_front = side.depthFromOwnGoal(ball) > side.depthFromOwnGoal(s.pose.position());
  if (in_area && in_front && (ball - s.pose.position()).norm() < kClearDistance &&
      s.ball.velocity.norm() < kClearSpeed) {
    rule_ = KeeperRule::kClear;
    // Behind the ball as seen from the own goal, facing away from it.
    const Vec2 away = (ball - side.ownGoal()).normalized();
    const double heading = fieldwards(side, std::atan2(away.y(), away.x()));
    const Vec2 local = s.ballLocal();
    out.target = ball - away * (params_.ball_distance - 0.02);
    out.command = motion.goTo(s.pose, s.measured_omega, out.target, heading, params_.capture_speed * 2.0,
                              s.dt);
    out.intention = msg::INTENTION_SHOOT;
    const bool aligned = std::abs(core::angleDiff(s.pose.theta, heading)) < 0.5;
    if (aligned && ballInKickRegion(local, params_.ball_distance) &&
        (last_kick_ns_ < 0 || s.stamp_ns - last_kick_ns_ >= kKickCooldownNs)) {
      out.kick = params_.clear_strength;
      last_kick_ns_ = s.stamp_ns;
    }
    return out;
  }
  rule_ = KeeperRule::kGuard;
  out.target = guardPoint(side, ball);
  out.command = motion.goTo(s.pose, s.measured_omega, out.target,
                            fieldwards(side, headingTo(s.pose.position(), ball)), params_.max_speed,
                            s.dt);
  out.intention = msg::INTENTION_BLOCK;
  return out;
}

}  // namespace omni::tactics::play

#include "tactics/play/skills.hpp"

#include <cmath>
#include <limits>

#include "core/planning/forbidden_zone.hpp"

namespace omni::tactics::play {

MotionCommand navigateTo(const Situation& s, Navigator& navigator, const Motion& motion,
                         const Vec2& target, double heading, double max_speed,
                         const std::vector<core::CircleObstacle>& keep_out) {
  const Vec2 here = s.pose.position();
  if ((target - here).norm() <= kRouteLookahead) {
    return motion.goTo(s.pose, s.measured_omega, target, heading, max_speed, s.dt);
  }
  const Route route = navigator.route(here, target, s.obstacles, keep_out);
  double remaining = 0.0;
  const Vec2 carrot = route.carrot(kRouteLookahead, &remaining);
  return motion.goVia(s.pose, s.measured_omega, carrot, remaining, heading, max_speed, s.dt);
}

double laneClearance(const std::vector<ObstacleView>& obstacles, const Vec2& from, const Vec2& to,
                     double ignore_radius) {
  double best = std::numeric_limits<double>::infinity();
  for (const ObstacleView& o : obstacles) {
    if ((o.position - to).norm() <= ignore_radius) continue;
    const double d = std::sqrt(core::segmentPointDistanceSq(from, to, o.position));
    best = std::min(best, d - o.radius - kBallRadius);
  }
  return best;
}

Vec2 predictBall(const BallView& ball, double t, double deceleration) {
  const double v = ball.velocity.norm();
  if (v < 1e-6 || t <= 0.0) return ball.position;
  const double t_stop = v / deceleration;
  const double tt = std::min(t, t_stop);
  const double travelled = v * tt - 0.5 * deceleration * tt * tt;
  return ball.position + ball.velocity / v * travelled;
}

bool ballAtFront(const Vec2& b, double ball_distance) {
  return b.x() > 0.5 * ball_distance && b.x() < ball_distance + 0.15 && std::abs(b.y()) < 0.15;
}

bool ballInKickRegion(const Vec2& b, double ball_distance) {
  return b.x() > 0.5 * ball_distance && b.x() < ball_distance + 0.08 && std::abs(b.y()) < 0.07;
}

double headingTo(const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  return std::atan2(d.y(), d.x());
}

std::optional<Vec2> receivePoint(const Situation& s, double ball_distance) {
  if (!s.ball.valid) return std::nullopt;
  const double speed = s.ball.velocity.norm();
  if (speed < kReceiveSpeed) return std::nullopt;
  const Vec2 dir = s.ball.velocity / speed;
  const Vec2 d = s.pose.position() - s.ball.position;
  const double along = d.dot(dir);
  if (along < ball_distance) return std::nullopt;  // rolling away, or already at the front
  const double lateral = std::abs(dir.x() * d.y() - dir.y() * d.x());
  if (lateral > kReceiveReach) return std::nullopt;
  return Vec2(s.ball.position + dir * along);  // the track's point nearest to the robot
}

BehaviourOutput receiveBall(const Situation& s, const Vec2& point, const PlayParams& params,
                            const Motion& motion) {
  BehaviourOutput out;
  out.intention = msg::INTENTION_RECEIVE;
  const double speed = s.ball.velocity.norm();
  const Vec2 dir = s.ball.velocity / speed;
  // The centre L behind the track's nearest point, E on it.
  const Vec2 target = s.side.clampInside(point + dir * params.ball_distance, 0.2);
  out.target = target;
  const Vec2 to = target - s.pose.position();
  Vec2 v = to * params.position_gain;
  if (v.norm() > params.max_speed) v *= params.max_speed / v.norm();
  const double gap = (s.ball.position - s.pose.position()).norm();
  if (gap < kCushionDistance + params.ball_distance) v += dir * std::max(speed - kCushionSlip, 0.0);
  const double facing = std::atan2(-dir.y(), -dir.x());
  const double omega = motion.headingRate(s.pose, s.measured_omega, facing);
  out.command = motion.command(s.pose, v, omega, params.max_acceleration, s.dt);
  return out;
}

}  // namespace omni::tactics::play

#include "field_sim/robot_front.hpp"

#include <algorithm>
#include <cmath>

#include "field_sim/drive_command.hpp"

namespace omni::field_sim {

RobotFront::RobotFront(const RobotBodyConfig& body, double ball_radius, double depth)
    : body_(body), plain_(body.radius + ball_radius), floor_(plain_ - std::max(depth, 0.0)) {}

double RobotFront::contactDistance(double bearing) const {
  const double phi = std::abs(core::wrapAngle(bearing));
  if (phi >= body_.mouth_half_angle) return plain_;
  const double f = phi / body_.mouth_half_angle;
  return floor_ + (plain_ - floor_) * f * f;
}

bool RobotFront::inKickRegion(const Vec2& ball) const {
  if (ball.x() <= 0.0 || std::abs(ball.y()) > body_.kick_half_width) return false;
  const double gap = ball.norm() - contactDistance(std::atan2(ball.y(), ball.x()));
  return gap <= body_.kick_reach;
}

bool RobotFront::inCaptureZone(const Vec2& ball) const {
  const double bearing = std::atan2(ball.y(), ball.x());
  if (std::abs(bearing) > body_.capture_half_angle) return false;
  return ball.norm() <= contactDistance(bearing) + 1e-3;
}

double RobotFront::kickSpeed(int strength) const {
  const int s = std::clamp(strength, 0, kMaxKickStrength);
  return body_.max_kick_speed * static_cast<double>(s) / kMaxKickStrength;
}

bool RobotFront::canHold(const Vec2& required, const Vec2& n) const {
  const double along = required.dot(n);
  const double across = std::abs(required.x() * n.y() - required.y() * n.x());
  if (along < -body_.max_pull_acceleration) return false;
  return across <= body_.lateral_grip_acceleration + body_.lateral_per_push * std::max(along, 0.0);
}

}  // namespace omni::field_sim

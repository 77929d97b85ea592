#include "core/geometry/pose2.hpp"

#include <cmath>
#include <numbers>

namespace omni::core {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (!std::isfinite(angle)) return angle;  // NaN/inf stay visible to the caller's checks.
  double a = std::fmod(angle + std::numbers::pi, kTwoPi);
  if (a <= 0.0) a += kTwoPi;  // fmod keeps the sign of its argument; map into (0, 2π].
  return a - std::numbers::pi;
}

double angleDiff(double a, double b) { return wrapAngle(a - b); }

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

Vec2 unitVector(double angle) { return {std::cos(angle), std::sin(angle)}; }

Vec2 Pose2::toParent(const Vec2& local) const { return position() + rotate(local, theta); }

Vec2 Pose2::toLocal(const Vec2& parent) const { return rotate(parent - position(), -theta); }

Pose2 Pose2::compose(const Pose2& child) const {
  const Vec2 p = toParent(child.position());
  return {p.x(), p.y(), wrapAngle(theta + child.theta)};
}

Pose2 Pose2::inverse() const {
  const Vec2 p = rotate(-position(), -theta);
  return {p.x(), p.y(), wrapAngle(-theta)};
}

Vec2 robotToWorldVelocity(const Vec2& v_robot, double theta) { return rotate(v_robot, theta); }

Vec2 worldToRobotVelocity(const Vec2& v_world, double theta) { return rotate(v_world, -theta); }

}  // namespace omni::core

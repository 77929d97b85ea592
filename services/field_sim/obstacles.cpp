#include "field_sim/obstacles.hpp"

#include <cmath>

namespace omni::field_sim {

MovingObstacle::MovingObstacle(const ObstacleConfig& config) : config_(config) {}

Vec2 MovingObstacle::position(double t) const {
  const ObstacleConfig& c = config_;
  switch (c.motion) {
    case ObstacleMotion::kStatic:
      return c.position;
    case ObstacleMotion::kLinear: {
      const double length = (c.end - c.position).norm();
      if (length == 0.0 || c.speed == 0.0) return c.position;
      const double u = std::fmod(c.speed * t / length, 2.0);  // legs: 0→1 out, 1→2 back
      const double f = u <= 1.0 ? u : 2.0 - u;
      return c.position + f * (c.end - c.position);
    }
    case ObstacleMotion::kCircular: {
      const double a = c.phase + c.angular_speed * t;
      return c.position + c.track_radius * Vec2(std::cos(a), std::sin(a));
    }
  }
  return c.position;
}

Vec2 MovingObstacle::velocity(double t) const {
  const ObstacleConfig& c = config_;
  switch (c.motion) {
    case ObstacleMotion::kStatic:
      return Vec2::Zero();
    case ObstacleMotion::kLinear: {
      const double length = (c.end - c.position).norm();
      if (length == 0.0 || c.speed == 0.0) return Vec2::Zero();
      const double u = std::fmod(c.speed * t / length, 2.0);
      const Vec2 dir = (c.end - c.position) / length;
      return (u < 1.0 ? c.speed : -c.speed) * dir;
    }
    case ObstacleMotion::kCircular: {
      const double a = c.phase + c.angular_speed * t;
      return c.track_radius * c.angular_speed * Vec2(-std::sin(a), std::cos(a));
    }
  }
  return Vec2::Zero();
}

}  // namespace omni::field_sim

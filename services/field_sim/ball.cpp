#include "field_sim/ball.hpp"

namespace omni::field_sim {

BallState rollFreely(const BallState& ball, double a, double dt) {
  const double speed = ball.velocity.norm();
  if (speed == 0.0) return ball;
  const Vec2 dir = ball.velocity / speed;
  if (a <= 0.0) return {ball.position + dt * ball.velocity, ball.velocity};
  const double t_stop = speed / a;
  if (t_stop <= dt) return {ball.position + (0.5 * speed * t_stop) * dir, Vec2::Zero()};
  return {ball.position + (speed * dt - 0.5 * a * dt * dt) * dir, (speed - a * dt) * dir};
}

Vec2 bounceVelocity(const Vec2& v, const Vec2& surface_velocity, const Vec2& n, double e) {
  const Vec2 relative = v - surface_velocity;
  const double approach = relative.dot(n);
  if (approach >= 0.0) return v;
  return v - (1.0 + e) * approach * n;
}

}  // namespace omni::field_sim

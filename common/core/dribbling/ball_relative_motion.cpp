#include "core/dribbling/ball_relative_motion.hpp"

namespace omni::core {

namespace {
// ω × r for ω along the vertical axis.
Vec2 crossZ(double omega, const Vec2& r) { return omega * Vec2(-r.y(), r.x()); }
}  // namespace

// (7.1) solved for a_B^m. ω×(ω×r) = −ω²r in the plane: the centripetal term.
Vec2 ballRelativeAcceleration(const Vec2& ball_acceleration, const Vec2& robot_acceleration,
                              double omega, double omega_dot, const BallInRobotFrame& ball) {
  const Vec2 coriolis = 2.0 * crossZ(omega, ball.velocity);
  const Vec2 euler = crossZ(omega_dot, ball.position);
  const Vec2 centripetal = -omega * omega * ball.position;
  return ball_acceleration - robot_acceleration - coriolis - euler - centripetal;
}

// (7.18–7.19): in robot axes (7.14–7.15) read a_E = a_R + (−Lω², Lω̇), so
// a_R = a_E + (Lω², −Lω̇), which gives the −Lω² and +Lω̇ terms of the thesis.
Vec2 ballRelativeAccelerationWhileDribbling(const PointE& e, const Vec2& ball_acceleration,
                                            const Vec2& e_acceleration, double omega,
                                            double omega_dot, const BallInRobotFrame& ball) {
  const double l = e.distance();
  const Vec2 robot_acceleration = e_acceleration + Vec2(l * omega * omega, -l * omega_dot);
  return ballRelativeAcceleration(ball_acceleration, robot_acceleration, omega, omega_dot, ball);
}

// (7.20–7.21)
Vec2 ballRelativeAccelerationNearE(const Vec2& ball_acceleration, const Vec2& e_acceleration) {
  return ball_acceleration - e_acceleration;
}

// (7.4)
bool keepsBallAgainstBorder(const Vec2& relative_acceleration, const Vec2& border_direction) {
  return relative_acceleration.dot(border_direction) <= 0.0;
}

DribblingCondition dribblingCondition(const BallInRobotFrame& ball,
                                      const Vec2& relative_acceleration) {
  return {.pressed = relative_acceleration.x() <= 0.0,
          .centring = ball.position.y() * relative_acceleration.y() <= 0.0};
}

}  // namespace omni::core

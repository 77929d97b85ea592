#include "core/dribbling/point_e.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::core {

PointE::PointE(double distance) : l_(distance) {
  if (!std::isfinite(distance) || distance <= 0.0) {
    throw std::invalid_argument("PointE distance L must be finite and > 0 m, got " +
                                std::to_string(distance));
  }
}

// (7.5–7.6) E = R + L·(cos θ, sin θ)
Vec2 PointE::position(const Pose2& robot) const {
  return robot.position() + l_ * unitVector(robot.theta);
}

// (7.7–7.8) ẋ_E = ẋ_R − Lω sin θ, ẏ_E = ẏ_R + Lω cos θ
Vec2 PointE::velocity(double theta, const Vec2& robot_velocity, double omega) const {
  return robot_velocity + l_ * omega * Vec2(-std::sin(theta), std::cos(theta));
}

// (7.9–7.11) the robot-frame inputs are rotated into the world frame by (3.2) first.
Vec2 PointE::velocityFromRobotFrame(double theta, const Vec2& robot_velocity_robot_frame,
                                    double omega) const {
  return velocity(theta, robotToWorldVelocity(robot_velocity_robot_frame, theta), omega);
}

// (7.26–7.27) read per ERRATA: world-frame inputs u1 = ẋ_E + Lω sin θ, u2 = ẏ_E − Lω cos θ
// of the linearised model (3.5), obtained from (7.7–7.8); the text calls them robot-frame.
Vec2 PointE::robotVelocity(double theta, const Vec2& e_velocity, double omega) const {
  return e_velocity - l_ * omega * Vec2(-std::sin(theta), std::cos(theta));
}

// (7.14–7.15), with (7.15) read per ERRATA as ÿ_E = ÿ_R + Lω̇ cos θ − Lω² sin θ (the text
// prints ẍ_R there).
Vec2 PointE::acceleration(double theta, const Vec2& robot_acceleration, double omega,
                          double omega_dot) const {
  const Vec2 radial = unitVector(theta);
  const Vec2 tangential(-radial.y(), radial.x());
  return robot_acceleration + l_ * omega_dot * tangential - l_ * omega * omega * radial;
}

// (7.16–7.17) in general form: (7.14–7.15) solved for the robot's acceleration. The thesis
// substitutes E's path acceleration (7.12–7.13) into it; those are robot-frame components
// (ERRATA), so a caller rotates pathAccelerationOfERobotFrame() into the world frame first.
Vec2 PointE::robotAcceleration(double theta, const Vec2& e_acceleration, double omega,
                               double omega_dot) const {
  const Vec2 radial = unitVector(theta);
  const Vec2 tangential(-radial.y(), radial.x());
  return e_acceleration - l_ * omega_dot * tangential + l_ * omega * omega * radial;
}

// (7.24–7.25)
Vec2 pathFollowingVelocityOfE(double v_e, double alpha_e, double theta_p) {
  return v_e * unitVector(alpha_e + theta_p);
}

// (7.12–7.13) read per ERRATA: sin(θ − θ_P), cos(θ − θ_P) are the robot-frame components of
// the path's normal acceleration c·v_E² (the text labels them world-frame). The tangential
// part is zero because E is driven at constant speed along the path (ch. 7.3.2).
Vec2 pathAccelerationOfERobotFrame(double curvature, double v_e, double delta_theta) {
  const double normal = curvature * v_e * v_e;
  return normal * Vec2(std::sin(delta_theta), std::cos(delta_theta));
}

}  // namespace omni::core

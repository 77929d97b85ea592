#pragma once
// Point E of the dribbling strategy (thesis ch. 7.3.1): the desired position of the ball's
// centre, fixed at (L, 0) in the robot frame, in front of the robot's dribbler. The dribbling
// controller steers E along the path (translation) and the robot's heading separately
// (rotation); these are E's kinematics that connect the two.
//
// The thesis gives no number for L. It is a property of the robot body (distance from the
// centre R to the ball's centre when the ball sits in the concave front), so it is a required
// parameter here.

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Kinematics of point E = R + L·(cos θ, sin θ) for a robot at pose (x_R, y_R, θ).
/// Velocities and accelerations are world-frame unless a name says robot frame.
class PointE {
 public:
  /// L [m], the distance from the robot's centre R to E; must be finite and > 0.
  explicit PointE(double distance);

  double distance() const { return l_; }

  /// E's world position for a robot pose.
  Vec2 position(const Pose2& robot) const;

  /// E's world velocity from the robot's world velocity (ẋ_R, ẏ_R) and turn rate ω.
  Vec2 velocity(double theta, const Vec2& robot_velocity, double omega) const;

  /// E's world velocity from the robot-frame velocity (ẋ_R^m, ẏ_R^m) and ω, the inputs of
  /// the robot's kinematic model (3.2).
  Vec2 velocityFromRobotFrame(double theta, const Vec2& robot_velocity_robot_frame,
                              double omega) const;

  /// The robot's world velocity (u1, u2) = (ẋ_R, ẏ_R) that moves E with e_velocity while the
  /// robot turns at ω: the inverse of velocity().
  Vec2 robotVelocity(double theta, const Vec2& e_velocity, double omega) const;

  /// E's world acceleration from the robot's world acceleration, ω and ω̇.
  Vec2 acceleration(double theta, const Vec2& robot_acceleration, double omega,
                    double omega_dot) const;

  /// The robot's world acceleration that gives E the world acceleration e_acceleration while
  /// the robot turns at ω with ω̇: the inverse of acceleration().
  Vec2 robotAcceleration(double theta, const Vec2& e_acceleration, double omega,
                         double omega_dot) const;

 private:
  double l_;
};

/// E's desired world velocity when it moves at speed v_E in direction α_e against the path
/// tangent θ_P (α_e is the path-frame direction the orthogonal-projection controller outputs).
Vec2 pathFollowingVelocityOfE(double v_e, double alpha_e, double theta_p);

/// E's acceleration while it follows a path of curvature c at constant speed v_E, in the
/// robot frame, with Δθ = θ − θ_P: only the normal part c·v_E² remains.
Vec2 pathAccelerationOfERobotFrame(double curvature, double v_e, double delta_theta);

}  // namespace omni::core

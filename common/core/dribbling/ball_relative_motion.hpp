#pragma once
// The ball's motion seen from the robot while it is dribbled (thesis ch. 7.2–7.3.3): the
// robot frame accelerates and rotates, so a ball that nothing pushes still accelerates in it,
// and the dribbler can keep the ball only while that relative acceleration presses the ball
// into the robot's front.

#include "core/dribbling/point_e.hpp"

namespace omni::core {

/// The ball's centre B relative to the robot, in the robot frame: (x_B^m, y_B^m) and
/// (ẋ_B^m, ẏ_B^m).
struct BallInRobotFrame {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
};

/// The ball's acceleration (ẍ_B^m, ÿ_B^m) observed in the robot frame, from (7.1) projected
/// onto the robot axes:
///   a_B^m = a_B − a_R − 2ω×v_B^m − ω̇×r_B^m − ω×(ω×r_B^m).
/// ball_acceleration is a_B, the ball's inertial acceleration (the external forces over m_B),
/// and robot_acceleration is a_R, both expressed in robot axes (the thesis' ẍ_Bm, ÿ_Bm).
Vec2 ballRelativeAcceleration(const Vec2& ball_acceleration, const Vec2& robot_acceleration,
                              double omega, double omega_dot, const BallInRobotFrame& ball);

/// (7.18–7.19): the same with the robot's acceleration written through E's acceleration
/// (7.16–7.17); e_acceleration is E's acceleration in robot axes, e.g.
/// pathAccelerationOfERobotFrame() while E follows a path.
Vec2 ballRelativeAccelerationWhileDribbling(const PointE& e, const Vec2& ball_acceleration,
                                            const Vec2& e_acceleration, double omega,
                                            double omega_dot, const BallInRobotFrame& ball);

/// (7.20–7.21): (7.18–7.19) for a ball resting at E, (x_B^m, y_B^m) = (L, 0) and zero relative
/// velocity. There the rotation terms cancel exactly and only a_B − a_E remains.
Vec2 ballRelativeAccelerationNearE(const Vec2& ball_acceleration, const Vec2& e_acceleration);

/// (7.4): the ball can be kept only while its relative acceleration (the force F_B^m over m_B)
/// has a non-positive projection on the direction of the border of the robot's front it would
/// leave along (the thesis' line BL, given in robot axes; its figure is lost, so the caller
/// supplies the direction).
bool keepsBallAgainstBorder(const Vec2& relative_acceleration, const Vec2& border_direction);

/// The dribbling condition the thesis draws from (7.4) and (7.18–7.19) (text after (7.19)).
struct DribblingCondition {
  /// ẍ_B^m ≤ 0: the ball is pressed into the robot's front along X_m.
  bool pressed = false;
  /// y_B^m·ÿ_B^m ≤ 0: the lateral acceleration does not drive the ball further from the line
  /// of E. The thesis asks ÿ_B^m to drive the ball to E and gives no bound for a ball exactly
  /// on that line, so y_B^m = 0 counts as centring.
  bool centring = false;
  bool holds() const { return pressed && centring; }
};

/// Evaluates DribblingCondition for a ball state and its relative acceleration.
DribblingCondition dribblingCondition(const BallInRobotFrame& ball,
                                      const Vec2& relative_acceleration);

}  // namespace omni::core

#pragma once
// Planar geometry shared by every model and controller: poses, angle wrapping, frame changes.
// Frames follow the thesis (ch. 3.3.1): world {W} fixed to the field, robot {M} with X_m
// along the robot's heading θ; angles in radians, counter-clockwise positive.

#include <Eigen/Core>

namespace omni::core {

using Vec2 = Eigen::Vector2d;

/// Wraps an angle to (−π, π].
double wrapAngle(double angle);

/// Smallest signed difference a − b, wrapped to (−π, π].
double angleDiff(double a, double b);

/// Rotates a vector by angle (counter-clockwise).
Vec2 rotate(const Vec2& v, double angle);

/// Unit vector along an angle.
Vec2 unitVector(double angle);

/// A planar pose: position (x, y) and orientation θ of a frame in its parent frame.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 position() const { return {x, y}; }

  /// Maps a point given in this pose's frame into the parent frame.
  Vec2 toParent(const Vec2& local) const;
  /// Maps a point given in the parent frame into this pose's frame.
  Vec2 toLocal(const Vec2& parent) const;

  /// The pose of frame `child` (given in this pose's frame) in the parent frame: this ∘ child.
  Pose2 compose(const Pose2& child) const;
  /// The parent frame seen from this pose, so that p.compose(p.inverse()) is the identity.
  Pose2 inverse() const;
};

/// Robot-frame velocity (ẋ_m, ẏ_m) → world frame at orientation θ: the upper block of (3.2).
Vec2 robotToWorldVelocity(const Vec2& v_robot, double theta);
/// World-frame velocity → robot frame at orientation θ: the upper block of the inverse of (3.2).
Vec2 worldToRobotVelocity(const Vec2& v_world, double theta);

}  // namespace omni::core

#pragma once
// The robot's front as the ball meets it: the indentation (dribbler), the kicker and the law
// that decides whether the dribbler keeps the ball.
//
// Shape. The body is a circle of radius R. Field players have a concave front of depth
// h = indentation_fraction · ball diameter (thesis ch. 2); it is modelled in polar form as the
// centre distance at which a ball touches the robot: d(φ) = d_floor + (d_body − d_floor)
// (φ/φ_m)² for |φ| < φ_m (the mouth), d_body = R + r_b elsewhere, d_floor = d_body − h. The
// contact normal is radial. This is continuous (no jumps when a ball slides along the rim)
// and lets the ball sink into the front by h straight ahead, as on the real robot.
//
// Holding (dribbling). A ball that touches the front within ±capture_half_angle, slowly
// (relative speed ≤ capture_speed), becomes held: it then moves rigidly with the robot at
// the relative position where it was caught. Each substep the simulation computes the
// acceleration the dribbler would have to give the ball on top of what the carpet does
// (a_req = a_front − a_rolling) and splits it along the push axis n (robot centre → ball) and
// across it. The ball stays while a_n ≥ −max_pull (the front can push without limit but pull
// only through the foam pad's grip) and |a_t| ≤ lateral_grip + lateral_per_push · max(a_n, 0)
// (a friction cone on the concave front plus the pad's grip). Otherwise it is lost and rolls
// freely with the velocity it had. This is the (7.4) picture of the thesis in its simplest
// physical form: braking harder than the carpet brakes the ball loses it forwards, turning
// without pushing loses it sideways, pushing while turning keeps it.

#include "core/geometry/pose2.hpp"
#include "field_sim/field_config.hpp"

namespace omni::field_sim {

/// Contact profile, kick region, kick speed and hold law of one robot's front.
class RobotFront {
 public:
  /// indentation_depth [m] ≥ 0 (0 for a flat front); body is taken as validated.
  RobotFront(const RobotBodyConfig& body, double ball_radius, double indentation_depth);

  /// Centre distance at which a ball at bearing φ (robot frame) touches the robot.
  double contactDistance(double bearing) const;
  /// Centre distance of a ball resting on the indentation's floor (bearing 0).
  double floorDistance() const { return floor_; }

  /// True iff a ball centred at `ball` (robot frame) is in front (x > 0), within
  /// kick_half_width of the x axis and within kick_reach of the front surface.
  bool inKickRegion(const Vec2& ball) const;
  /// True iff a ball at `ball` (robot frame) touches the front within ±capture_half_angle.
  bool inCaptureZone(const Vec2& ball) const;
  /// Ball speed for a kick strength 0..128: linear, max_kick_speed at 128, 0 for 0.
  double kickSpeed(int strength) const;
  /// The hold law above: can the dribbler give the ball `required` [m/s², any frame] along
  /// push axis `n` (unit, robot centre → ball, same frame)?
  bool canHold(const Vec2& required, const Vec2& n) const;

  const RobotBodyConfig& body() const { return body_; }

 private:
  RobotBodyConfig body_;
  double plain_;  // d_body
  double floor_;  // d_floor
};

}  // namespace omni::field_sim

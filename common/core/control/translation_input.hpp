#pragma once
// The two pieces both path-following controllers of ch. 4.2 share: the exponential approach
// angle that steers the robot onto the path, and the world-frame input of the linearized
// system (3.5) that moves the robot at the desired speed along a chosen direction.

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Angle between the commanded direction and the path tangent that makes the robot approach
/// the path along an exponential curve: arctan(−k·d) for a signed lateral distance d (positive
/// left of the tangent) and gain k > 0. (4.11) with d = x_n, (4.22) with d = y_e.
double exponentialApproachAngle(double gain, double lateral_distance);

/// World-frame translation input (u1, u2) of (3.5) for speed v_d along world direction α:
/// u1 = v_d cos α, u2 = v_d sin α; (3.22–3.23).
Vec2 translationInput(double desired_speed, double direction);

}  // namespace omni::core

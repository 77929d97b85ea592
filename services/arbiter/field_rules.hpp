#pragma once
// Where the referee puts the ball, and which line a ball crossed: the field geometry of the
// rules, in the world frame (origin at the centre spot, goals at x = +-length/2). Team 0 attacks
// the goal at +x, team 1 the goal at -x, in both halves (no side switch in simulation).

#include <cstdint>

#include "field_sim/field_config.hpp"

namespace omni::arbiter {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// The line a ball left the field over.
enum class OutLine { kTouchLine, kGoalLine };

/// Which line a ball whose centre is at `p` (outside the lines) crossed: the one it is farther
/// beyond; a point beyond both by the same amount counts as over the goal line.
OutLine classifyOut(const field_sim::FieldGeometry& field, Point p);

/// The team defending the goal at the side of x (x > 0: the goal at +x, team 1's).
std::uint8_t defenderOf(double x);

/// Throw-in spot: on the touch line's side of `out`, `inset` inside it; x clamped to `inset`
/// inside the goal lines.
Point throwInSpot(const field_sim::FieldGeometry& field, Point out, double inset);
/// Corner spot: the corner on the side of `out`, `inset` inside both lines.
Point cornerSpot(const field_sim::FieldGeometry& field, Point out, double inset);
/// Goal kick spot: the goal area's front corner on the side of `out` (a field without a marked
/// goal area: 0.75 m in front of the goal line, on the side of `out`, 1 m off the axis).
Point goalKickSpot(const field_sim::FieldGeometry& field, Point out);
/// `p` moved to at least `inset` inside every outer line.
Point movedInside(const field_sim::FieldGeometry& field, Point p, double inset);

}  // namespace omni::arbiter

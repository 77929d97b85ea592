#pragma once
// Contact geometry of the simulator's bodies: circles (robots, obstacles, the ball) against
// circles and line segments (walls, goal frames). Contacts are resolved by moving bodies apart
// (position correction); with substeps of a few millimetres nothing tunnels.

#include "core/geometry/pose2.hpp"

namespace omni::field_sim {

using core::Vec2;

/// A line segment from a to b.
struct Segment {
  Vec2 a;
  Vec2 b;
};

/// A circle (field line circles, bodies).
struct Circle {
  Vec2 centre;
  double radius;
};

/// The point of segment s nearest to p.
Vec2 closestPointOnSegment(const Segment& s, const Vec2& p);

/// An overlap: `normal` is the unit direction that moves the first body out of the second,
/// `depth` how far it must move (> 0).
struct Contact {
  bool touching = false;
  Vec2 normal = Vec2::UnitX();
  double depth = 0.0;
};

/// Circle (centre, radius) against segment s. A centre exactly on the segment is pushed along
/// the segment's left normal, so the result is always defined.
Contact circleSegmentContact(const Vec2& centre, double radius, const Segment& s);

/// Circle 1 against circle 2 (normal from 2 towards 1). Coincident centres separate along +x.
Contact circleCircleContact(const Vec2& c1, double r1, const Vec2& c2, double r2);

/// True iff the segment from p to q passes closer than `radius` to `centre`.
bool segmentHitsCircle(const Vec2& p, const Vec2& q, const Vec2& centre, double radius);

/// Smallest t ≥ 0 with origin + t·direction on the circle, or a negative value if the ray
/// misses it (direction need not be unit; t is in units of it).
double rayCircleEntry(const Vec2& origin, const Vec2& direction, const Vec2& centre, double radius);

}  // namespace omni::field_sim

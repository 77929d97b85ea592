#include "field_sim/collisions.hpp"

#include <algorithm>
#include <cmath>

namespace omni::field_sim {

Vec2 closestPointOnSegment(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return s.a;
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

Contact circleSegmentContact(const Vec2& centre, double radius, const Segment& s) {
  const Vec2 closest = closestPointOnSegment(s, centre);
  const Vec2 away = centre - closest;
  const double dist = away.norm();
  if (dist >= radius) return {};
  Vec2 normal;
  if (dist > 1e-12) {
    normal = away / dist;
  } else {
    const Vec2 d = s.b - s.a;
    normal = d.norm() > 0.0 ? Vec2(-d.y(), d.x()).normalized() : Vec2(Vec2::UnitX());
  }
  return {true, normal, radius - dist};
}

Contact circleCircleContact(const Vec2& c1, double r1, const Vec2& c2, double r2) {
  const Vec2 away = c1 - c2;
  const double dist = away.norm();
  const double reach = r1 + r2;
  if (dist >= reach) return {};
  const Vec2 normal = dist > 1e-12 ? Vec2(away / dist) : Vec2(Vec2::UnitX());
  return {true, normal, reach - dist};
}

bool segmentHitsCircle(const Vec2& p, const Vec2& q, const Vec2& centre, double radius) {
  return (closestPointOnSegment({p, q}, centre) - centre).norm() < radius;
}

double rayCircleEntry(const Vec2& origin, const Vec2& direction, const Vec2& centre, double radius) {
  // |o + t d − c|² = r²  →  a t² + 2 b t + k = 0
  const Vec2 oc = origin - centre;
  const double a = direction.squaredNorm();
  if (a == 0.0) return -1.0;
  const double b = oc.dot(direction);
  const double k = oc.squaredNorm() - radius * radius;
  const double disc = b * b - a * k;
  if (disc < 0.0) return -1.0;
  const double root = std::sqrt(disc);
  const double t_near = (-b - root) / a;
  const double t_far = (-b + root) / a;
  if (t_near >= 0.0) return t_near;
  return t_far >= 0.0 ? 0.0 : -1.0;  // origin inside: entered already
}

}  // namespace omni::field_sim

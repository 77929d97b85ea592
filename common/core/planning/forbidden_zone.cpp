#include "core/planning/forbidden_zone.hpp"

#include <algorithm>
#include <cmath>

namespace omni::core {

ForbiddenZone::ForbiddenZone(const FieldMap& map, const PotentialParams& params) {
  validate(params);
  border_mu_ = omni::core::borderMinDistance(params.robot_radius, params.safety_margin);
  free_hl_ = map.halfLength() - border_mu_;
  free_hw_ = map.halfWidth() - border_mu_;
  discs_.reserve(map.obstacles().size());
  for (const CircleObstacle& o : map.obstacles()) {
    discs_.push_back(
        {o.centre, omni::core::obstacleMinDistance(o.radius, params.robot_radius, params.safety_margin)});
  }
}

bool ForbiddenZone::insideFreeRectangle(const Vec2& p) const {
  return std::abs(p.x()) <= free_hl_ && std::abs(p.y()) <= free_hw_;
}

bool ForbiddenZone::contains(const Vec2& p) const {
  if (!insideFreeRectangle(p)) return true;
  for (const Disc& d : discs_) {
    if ((p - d.centre).squaredNorm() < d.mu * d.mu) return true;
  }
  return false;
}

bool ForbiddenZone::segmentClear(const Vec2& a, const Vec2& b) const {
  if (!insideFreeRectangle(a) || !insideFreeRectangle(b)) return false;
  for (const Disc& d : discs_) {
    if (segmentPointDistanceSq(a, b, d.centre) < d.mu * d.mu) return false;
  }
  return true;
}

double segmentPointDistanceSq(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a;
  const double len_sq = ab.squaredNorm();
  double t = 0.0;
  if (len_sq > 0.0) t = std::clamp((c - a).dot(ab) / len_sq, 0.0, 1.0);
  return (a + t * ab - c).squaredNorm();
}

}  // namespace omni::core

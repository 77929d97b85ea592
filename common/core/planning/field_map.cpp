#include "core/planning/field_map.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace omni::core {

FieldMap::FieldMap(double length, double width, const Vec2& target,
                   std::vector<CircleObstacle> obstacles)
    : length_(length), width_(width), target_(target), obstacles_(std::move(obstacles)) {
  if (!std::isfinite(length) || length <= 0.0) {
    throw std::invalid_argument("FieldMap: length must be finite and > 0 m");
  }
  if (!std::isfinite(width) || width <= 0.0) {
    throw std::invalid_argument("FieldMap: width must be finite and > 0 m");
  }
  if (!target.allFinite() || !contains(target)) {
    throw std::invalid_argument(
        "FieldMap: target must be finite and inside the field (|x| <= length/2, |y| <= width/2)");
  }
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const CircleObstacle& o = obstacles_[i];
    if (!o.centre.allFinite()) {
      throw std::invalid_argument("FieldMap: obstacle " + std::to_string(i) +
                                  " centre must be finite");
    }
    if (!std::isfinite(o.radius) || o.radius < 0.0) {
      throw std::invalid_argument("FieldMap: obstacle " + std::to_string(i) +
                                  " radius must be finite and >= 0 m");
    }
  }
}

bool FieldMap::contains(const Vec2& p) const {
  return std::abs(p.x()) <= halfLength() && std::abs(p.y()) <= halfWidth();
}

}  // namespace omni::core

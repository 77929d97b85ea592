#include "core/paths/line_circle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace omni::core {

LinePath::LinePath(const Vec2& start, const Vec2& end) : start_(start) {
  const Vec2 d = end - start;
  length_ = d.norm();
  if (!start.allFinite() || !end.allFinite() || !(length_ > 0.0) || !std::isfinite(length_)) {
    throw std::invalid_argument("LinePath: start and end must be distinct finite points");
  }
  dir_ = d / length_;
  heading_ = std::atan2(dir_.y(), dir_.x());
}

PathPoint LinePath::at(double s) const {
  const double sc = normalize(s);
  return {sc, start_ + sc * dir_, heading_, 0.0};
}

PathProjection LinePath::project(const Vec2& p, std::optional<double> hint) const {
  if (!p.allFinite()) return Path::project(p, hint);  // the base handles non-finite input
  return projectionAt(p, (p - start_).dot(dir_));
}

CirclePath::CirclePath(const Vec2& centre, double radius, bool counter_clockwise,
                       double start_angle)
    : centre_(centre), radius_(radius), sign_(counter_clockwise ? 1.0 : -1.0),
      start_angle_(start_angle) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("CirclePath: radius must be positive and finite");
  }
  if (!centre.allFinite() || !std::isfinite(start_angle)) {
    throw std::invalid_argument("CirclePath: centre and start_angle must be finite");
  }
}

double CirclePath::length() const { return 2.0 * std::numbers::pi * radius_; }

PathPoint CirclePath::at(double s) const {
  const double sc = normalize(s);
  const double phi = start_angle_ + sign_ * sc / radius_;
  return {sc, centre_ + radius_ * unitVector(phi),
          wrapAngle(phi + sign_ * std::numbers::pi / 2), sign_ / radius_};
}

PathProjection CirclePath::project(const Vec2& p, std::optional<double> hint) const {
  if (!p.allFinite()) return Path::project(p, hint);  // the base handles non-finite input
  const Vec2 d = p - centre_;
  // At the centre every point of the circle is closest: keep the hint (continuity) or s = 0.
  if (d.norm() < 1e-12 * radius_) return projectionAt(p, hint.value_or(0.0));
  const double phi = std::atan2(d.y(), d.x());
  const double arc = wrapAngle(sign_ * (phi - start_angle_));
  return projectionAt(p, arc * radius_);
}

}  // namespace omni::core

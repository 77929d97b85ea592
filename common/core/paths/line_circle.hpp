#pragma once
// The two analytic paths: a straight segment and a circle, with exact projections.

#include "core/paths/path.hpp"

namespace omni::core {

/// Straight segment from `start` to `end` (open path).
class LinePath final : public Path {
 public:
  LinePath(const Vec2& start, const Vec2& end);
  double length() const override { return length_; }
  bool closed() const override { return false; }
  PathPoint at(double s) const override;
  PathProjection project(const Vec2& p, std::optional<double> hint = std::nullopt) const override;

 private:
  Vec2 start_;
  Vec2 dir_;
  double heading_;
  double length_;
};

/// Circle of `radius` around `centre`, run counter-clockwise (or clockwise), starting at angle
/// `start_angle` from the centre. Curvature ±1/radius.
class CirclePath final : public Path {
 public:
  CirclePath(const Vec2& centre, double radius, bool counter_clockwise = true,
             double start_angle = 0.0);
  double length() const override;
  bool closed() const override { return true; }
  PathPoint at(double s) const override;
  PathProjection project(const Vec2& p, std::optional<double> hint = std::nullopt) const override;

 private:
  Vec2 centre_;
  double radius_;
  double sign_;  // +1 counter-clockwise, −1 clockwise
  double start_angle_;
};

}  // namespace omni::core

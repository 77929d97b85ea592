#pragma once
// The region the planned path must never touch: closer than μ_O,i (7.32) to an obstacle centre
// or closer than μ_B (7.36) to a border line (or outside the field). Inside it the barriers of
// (7.30)/(7.34) sit on their plateau and carry no gradient, so it is also where the potential
// stops guiding the robot.

#include <vector>

#include "core/planning/field_map.hpp"
#include "core/planning/potential_field.hpp"

namespace omni::core {

/// Point and segment tests against the forbidden zone of one FieldMap.
class ForbiddenZone {
 public:
  /// Throws std::invalid_argument when params fail validate().
  ForbiddenZone(const FieldMap& map, const PotentialParams& params = {});

  /// True when p lies in the forbidden zone: ‖p − o_i‖ < μ_O,i for some obstacle, or p is closer
  /// than μ_B to a border line or outside the field. Points exactly at μ are allowed.
  bool contains(const Vec2& p) const;
  /// True when every point of the segment a–b keeps out of the forbidden zone. The free part
  /// of the field is a rectangle minus discs: the rectangle part is convex, so checking the
  /// end points suffices there, and each disc is checked by its distance to the segment.
  bool segmentClear(const Vec2& a, const Vec2& b) const;

  /// μ_B of (7.36) [m].
  double borderMinDistance() const { return border_mu_; }
  /// μ_O,i of (7.32) for obstacle i (same order as the map's obstacles) [m].
  double obstacleMinDistance(std::size_t i) const { return discs_[i].mu; }
  /// Half extents of the free rectangle: the field shrunk by μ_B on every side (may be < 0,
  /// when the field is too small for the robot).
  double freeHalfLength() const { return free_hl_; }
  double freeHalfWidth() const { return free_hw_; }
  std::size_t obstacleCount() const { return discs_.size(); }
  const Vec2& obstacleCentre(std::size_t i) const { return discs_[i].centre; }

 private:
  struct Disc {
    Vec2 centre;
    double mu;
  };
  bool insideFreeRectangle(const Vec2& p) const;

  std::vector<Disc> discs_;
  double border_mu_;
  double free_hl_;
  double free_hw_;
};

/// Squared distance from point c to the segment a–b (a point when a = b).
double segmentPointDistanceSq(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace omni::core

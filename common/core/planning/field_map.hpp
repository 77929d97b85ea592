#pragma once
// The planning world of ch. 7.5: a rectangular field centred at the origin, circular obstacles
// and the target point. A FieldMap is one snapshot; the planner is asked again with a new one
// whenever the world changes (the dynamic path of ch. 7.5).

#include <vector>

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Field of the RoboCup Middle Size League [m].
inline constexpr double kMslFieldLength = 18.0;
inline constexpr double kMslFieldWidth = 12.0;
/// The laboratory field of the experiments in ch. 7.5.4 [m].
inline constexpr double kLabFieldLength = 5.1;
inline constexpr double kLabFieldWidth = 4.2;

/// A circular obstacle: centre in world coordinates and radius r_O [m] (7.32).
/// The default radius is r_O of Table 7.1.
struct CircleObstacle {
  Vec2 centre = Vec2::Zero();
  double radius = 0.30;
};

/// A validated planning world: a length × width rectangle centred at the origin (x along the
/// length), obstacles and the target point g of (7.28).
class FieldMap {
 public:
  /// Throws std::invalid_argument unless length and width are finite and > 0, the target is
  /// finite and inside the rectangle (its border included), and every obstacle has a finite
  /// centre and a finite radius ≥ 0. Obstacles may stand outside the field (a robot beyond the
  /// lines still blocks the way along them).
  FieldMap(double length, double width, const Vec2& target,
           std::vector<CircleObstacle> obstacles = {});

  double length() const { return length_; }
  double width() const { return width_; }
  double halfLength() const { return 0.5 * length_; }
  double halfWidth() const { return 0.5 * width_; }
  const Vec2& target() const { return target_; }
  const std::vector<CircleObstacle>& obstacles() const { return obstacles_; }

  /// True when p lies inside the field rectangle or on its border.
  bool contains(const Vec2& p) const;

 private:
  double length_;
  double width_;
  Vec2 target_;
  std::vector<CircleObstacle> obstacles_;
};

}  // namespace omni::core

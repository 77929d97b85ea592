#pragma once
// The reference path interface every path follower and planner shares (thesis ch. 4.2).
// A path is parameterised by its arc length s ∈ [0, length()]; a closed path wraps s modulo
// its length. Curvature is signed: positive when the path turns left (counter-clockwise).

#include <optional>

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Point, tangent direction θ_P and signed curvature c at one arc length.
struct PathPoint {
  double s = 0.0;
  Vec2 position = Vec2::Zero();
  double heading = 0.0;    ///< θ_P: angle of the tangent X_t against the world X axis
  double curvature = 0.0;  ///< c(s) = dθ_P/ds
};

/// Orthogonal projection Q of a point R on the path (fig. 4.1).
struct PathProjection {
  PathPoint point;                ///< Q with its tangent and curvature
  double signed_distance = 0.0;   ///< x_n: positive when R lies left of the tangent
};

class Path {
 public:
  virtual ~Path() = default;

  /// Total arc length [m].
  virtual double length() const = 0;
  /// True when the path is a loop; s then wraps modulo length().
  virtual bool closed() const = 0;
  /// Point, tangent and curvature at arc length s (wrapped when closed, clamped when open).
  virtual PathPoint at(double s) const = 0;

  /// The closest path point to `p` (orthogonal projection). Without a hint the search is
  /// global. With the previous projection's s as hint it follows the hinted branch: the closest
  /// point within ±0.5 m of arc length around the hint wins, however close another branch is,
  /// so the projection stays continuous where a path crosses itself or where several points are
  /// equally close (the centre of curvature); only when that local minimum lies on the window's
  /// edge (the hint is stale) does the global closest point take over. Pass no hint after a
  /// reset or a new path. Never returns a non-finite value for a finite p.
  virtual PathProjection project(const Vec2& p, std::optional<double> hint = std::nullopt) const;

  /// s mapped into the path's parameter range (wrapped or clamped).
  double normalize(double s) const;

 protected:
  /// Signed distance and projection record for a known closest arc length.
  PathProjection projectionAt(const Vec2& p, double s) const;

  /// Arc length in [lo, hi] (lo may be < 0 and hi > length() on a closed path) of the point
  /// closest to `p`, not yet normalized. project() builds its hint policy on this search; the
  /// default samples every 2 cm and refines the best local minima by golden-section search, a
  /// path with an exact closest-point formula overrides it.
  virtual double closestArcLength(const Vec2& p, double lo, double hi) const;
};

}  // namespace omni::core

#pragma once
// A waypoint polyline (e.g. a grid planner's path) with the tangent and curvature smoothing of
// thesis ch. 7.5.4.

#include <vector>

#include "core/paths/path.hpp"

namespace omni::core {

/// Parameters of the ch. 7.5.4 waypoint smoothing.
struct PolylineSmoothing {
  /// m: number of points P_i … P_{i+m−1} averaged for the tangent at P_i (thesis: 10), >= 2.
  /// m = 2 gives the plain direction of the segment leaving P_i.
  int window = 10;
  /// k_c: gain from the tangent change between neighbouring waypoints to the curvature
  /// (thesis: 0.5), finite and >= 0.
  double curvature_gain = 0.5;
};

/// (ch. 7.5.4) smoothed tangents θ_P,i = direction of ((1/m)·Σ_{j=i}^{i+m−1} P_j) − P_i.
/// The window wraps on a closed path and holds min(m, n) points; on an open path it is cut at
/// the last point (the thesis' "m takes the number of points left"). Where the mean coincides
/// with P_i (the last point of an open path, whose window is itself), the tangent is the
/// direction of the segment at P_i (leaving it, or arriving at the end of an open path).
/// Requires >= 2 points with no two consecutive ones equal; throws std::invalid_argument else.
std::vector<double> smoothedTangents(const std::vector<Vec2>& points, bool closed, int window);

/// (ch. 7.5.4, ERRATA) c_i = k_c·wrap(θ_P,i − θ_P,i−1). The difference is wrapped to (−π, π]
/// and not divided by the waypoint spacing, as in the thesis, so c_i is an angle scaled by k_c:
/// it equals the geometric curvature only for k_c = 1/spacing. On an open path the first point
/// has no predecessor and takes its successor's value; a closed path uses θ_P,n−1 before θ_P,0.
std::vector<double> waypointCurvatures(const std::vector<double>& tangents, bool closed,
                                       double curvature_gain);

/// Path through waypoints joined by straight segments, parameterised by arc length, open or
/// closed (the last point joins the first). Position is linear along each segment; heading and
/// curvature carry the smoothed waypoint values θ_P,i and c_i of ch. 7.5.4 and are linearly
/// interpolated between the two waypoints of a segment (the heading along the shorter turn), so
/// both are continuous in s and at a waypoint equal the thesis' values exactly. Consequently
/// the heading is the smoothed one, not the segment direction, and the signed distance of a
/// projection is measured along the normal of that smoothed heading (the path frame's y axis).
/// Projection is exact: the closest point over the segments.
class PolylinePath final : public Path {
 public:
  /// Consecutive repeated points are dropped, and on a closed path a last point equal to the
  /// first. Throws std::invalid_argument for a non-finite point, fewer than 2 distinct points
  /// (3 when closed) or smoothing parameters out of range.
  explicit PolylinePath(std::vector<Vec2> points, bool closed = false,
                        PolylineSmoothing smoothing = {});

  double length() const override { return arc_.back(); }
  bool closed() const override { return closed_; }
  PathPoint at(double s) const override;

  /// The (de-duplicated) waypoints with their arc length, θ_P,i and c_i.
  const std::vector<PathPoint>& vertices() const { return vertices_; }

 protected:
  double closestArcLength(const Vec2& p, double lo, double hi) const override;

 private:
  // Closest arc length on the segments over [a, b] ⊆ [0, length()]; updates best_s/best_d.
  void closestOnSegments(const Vec2& p, double a, double b, double offset, double& best_s,
                         double& best_d) const;

  std::vector<PathPoint> vertices_;
  std::vector<Vec2> direction_;  // unit vector of segment k (vertex k → k+1, wrapping)
  std::vector<double> arc_;      // s at the start of segment k; back() is length()
  bool closed_;
};

}  // namespace omni::core

#pragma once
// The field as geometry: the solid things bodies bounce off (border wall, goal frames), the
// white lines the camera sees, and the regions the referee cares about (in, out, goal).

#include <vector>

#include "field_sim/collisions.hpp"
#include "field_sim/field_config.hpp"

namespace omni::field_sim {

/// Solid segments, field lines and region tests of one FieldGeometry.
class FieldLayout {
 public:
  explicit FieldLayout(const FieldGeometry& geometry);

  /// Border wall (a closed rectangle wall_margin outside the lines) and, per goal, its two
  /// sides and back; the posts are the sides' ends on the goal line.
  const std::vector<Segment>& solids() const { return solids_; }
  /// How many of solids() belong to the border wall (they come first).
  std::size_t wallCount() const { return 4; }

  /// Straight field lines: outer lines, halfway line, penalty and goal areas (if marked).
  const std::vector<Segment>& lineSegments() const { return line_segments_; }
  /// Circular field lines: the centre circle (if marked).
  const std::vector<Circle>& lineCircles() const { return line_circles_; }

  /// Distances t ∈ (min_t, max_t] at which the ray origin + t·direction (unit) crosses a field
  /// line, in increasing order.
  std::vector<double> lineCrossings(const Vec2& origin, const Vec2& direction, double min_t,
                                    double max_t) const;

  /// +1 (−1) if a ball of radius r centred at p is wholly behind the goal line at +x (−x)
  /// between the posts: a goal. 0 otherwise, and always 0 for a field without goals.
  int goalSide(const Vec2& p, double r) const;
  /// True iff a ball of radius r at p is wholly outside the outer lines.
  bool whollyOut(const Vec2& p, double r) const;
  /// True iff p is on or inside the outer lines.
  bool insideLines(const Vec2& p) const;

  const FieldGeometry& geometry() const { return geometry_; }

 private:
  FieldGeometry geometry_;
  std::vector<Segment> solids_;
  std::vector<Segment> line_segments_;
  std::vector<Circle> line_circles_;
};

}  // namespace omni::field_sim

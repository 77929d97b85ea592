#include "field_sim/field_layout.hpp"

#include <algorithm>
#include <cmath>

namespace omni::field_sim {
namespace {

void addRectangle(std::vector<Segment>& out, double x0, double y0, double x1, double y1) {
  out.push_back({{x0, y0}, {x1, y0}});
  out.push_back({{x1, y0}, {x1, y1}});
  out.push_back({{x1, y1}, {x0, y1}});
  out.push_back({{x0, y1}, {x0, y0}});
}

// Three sides of an area in front of the goal line at x = side·hl: the goal line part is the
// outer line already.
void addArea(std::vector<Segment>& out, double side, double hl, double width, double depth) {
  if (width <= 0.0 || depth <= 0.0) return;
  const double x_line = side * hl;
  const double x_in = side * (hl - depth);
  const double hw = 0.5 * width;
  out.push_back({{x_line, hw}, {x_in, hw}});
  out.push_back({{x_in, hw}, {x_in, -hw}});
  out.push_back({{x_in, -hw}, {x_line, -hw}});
}

// Ray parameter t where origin + t·dir crosses segment s, or −1.
double raySegment(const Vec2& origin, const Vec2& dir, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double denom = dir.x() * e.y() - dir.y() * e.x();
  if (std::abs(denom) < 1e-12) return -1.0;  // parallel: a grazing ray sees no crossing
  const Vec2 w = s.a - origin;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * dir.y() - w.y() * dir.x()) / denom;
  return (u >= 0.0 && u <= 1.0) ? t : -1.0;
}

}  // namespace

FieldLayout::FieldLayout(const FieldGeometry& g) : geometry_(g) {
  const double hl = 0.5 * g.length;
  const double hw = 0.5 * g.width;
  addRectangle(solids_, -hl - g.wall_margin, -hw - g.wall_margin, hl + g.wall_margin,
               hw + g.wall_margin);
  if (g.goal_width > 0.0 && g.goal_depth > 0.0) {
    const double gw = 0.5 * g.goal_width;
    for (double side : {1.0, -1.0}) {
      const double x_line = side * hl;
      const double x_back = side * (hl + g.goal_depth);
      solids_.push_back({{x_line, gw}, {x_back, gw}});
      solids_.push_back({{x_back, gw}, {x_back, -gw}});
      solids_.push_back({{x_back, -gw}, {x_line, -gw}});
    }
  }

  addRectangle(line_segments_, -hl, -hw, hl, hw);
  line_segments_.push_back({{0.0, -hw}, {0.0, hw}});
  for (double side : {1.0, -1.0}) {
    addArea(line_segments_, side, hl, g.penalty_area_width, g.penalty_area_depth);
    addArea(line_segments_, side, hl, g.goal_area_width, g.goal_area_depth);
  }
  if (g.centre_circle_radius > 0.0) line_circles_.push_back({Vec2::Zero(), g.centre_circle_radius});
}

std::vector<double> FieldLayout::lineCrossings(const Vec2& origin, const Vec2& direction,
                                               double min_t, double max_t) const {
  std::vector<double> hits;
  auto keep = [&](double t) {
    if (t > min_t && t <= max_t) hits.push_back(t);
  };
  for (const Segment& s : line_segments_) keep(raySegment(origin, direction, s));
  for (const Circle& c : line_circles_) {
    // Both crossings of the circle line count.
    const Vec2 oc = origin - c.centre;
    const double b = oc.dot(direction);
    const double disc = b * b - (oc.squaredNorm() - c.radius * c.radius);
    if (disc <= 0.0) continue;
    const double root = std::sqrt(disc);
    keep(-b - root);
    keep(-b + root);
  }
  std::sort(hits.begin(), hits.end());
  return hits;
}

int FieldLayout::goalSide(const Vec2& p, double r) const {
  if (geometry_.goal_width <= 0.0 || geometry_.goal_depth <= 0.0) return 0;
  if (std::abs(p.y()) >= 0.5 * geometry_.goal_width) return 0;
  const double line = 0.5 * geometry_.length + r;
  if (p.x() > line) return 1;
  if (p.x() < -line) return -1;
  return 0;
}

bool FieldLayout::whollyOut(const Vec2& p, double r) const {
  return std::abs(p.x()) > 0.5 * geometry_.length + r || std::abs(p.y()) > 0.5 * geometry_.width + r;
}

bool FieldLayout::insideLines(const Vec2& p) const {
  return std::abs(p.x()) <= 0.5 * geometry_.length && std::abs(p.y()) <= 0.5 * geometry_.width;
}

}  // namespace omni::field_sim

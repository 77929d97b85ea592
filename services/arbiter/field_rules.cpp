#include "arbiter/field_rules.hpp"

#include <algorithm>
#include <cmath>

namespace omni::arbiter {
namespace {

double sideOf(double v) { return v < 0.0 ? -1.0 : 1.0; }

}  // namespace

OutLine classifyOut(const field_sim::FieldGeometry& field, Point p) {
  const double beyond_goal = std::abs(p.x) - field.length / 2.0;
  const double beyond_touch = std::abs(p.y) - field.width / 2.0;
  return beyond_touch > beyond_goal ? OutLine::kTouchLine : OutLine::kGoalLine;
}

std::uint8_t defenderOf(double x) { return x > 0.0 ? 1 : 0; }

Point throwInSpot(const field_sim::FieldGeometry& field, Point out, double inset) {
  const double hx = std::max(0.0, field.length / 2.0 - inset);
  return {std::clamp(out.x, -hx, hx), sideOf(out.y) * std::max(0.0, field.width / 2.0 - inset)};
}

Point cornerSpot(const field_sim::FieldGeometry& field, Point out, double inset) {
  return {sideOf(out.x) * std::max(0.0, field.length / 2.0 - inset),
          sideOf(out.y) * std::max(0.0, field.width / 2.0 - inset)};
}

Point goalKickSpot(const field_sim::FieldGeometry& field, Point out) {
  const bool marked = field.goal_area_width > 0.0 && field.goal_area_depth > 0.0;
  const double depth = marked ? field.goal_area_depth : 0.75;
  const double half_width = marked ? field.goal_area_width / 2.0 : std::min(1.0, field.width / 4.0);
  return {sideOf(out.x) * (field.length / 2.0 - depth), sideOf(out.y) * half_width};
}

Point movedInside(const field_sim::FieldGeometry& field, Point p, double inset) {
  const double hx = std::max(0.0, field.length / 2.0 - inset);
  const double hy = std::max(0.0, field.width / 2.0 - inset);
  return {std::clamp(p.x, -hx, hx), std::clamp(p.y, -hy, hy)};
}

}  // namespace omni::arbiter

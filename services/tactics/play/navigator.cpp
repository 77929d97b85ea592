#include "tactics/play/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/planning/forbidden_zone.hpp"
#include "core/planning/path_simplify.hpp"

namespace omni::tactics::play {

double Route::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    total += (waypoints[i] - waypoints[i - 1]).norm();
  }
  return total;
}

Vec2 Route::carrot(double lookahead, double* remaining) const {
  if (waypoints.empty()) {
    if (remaining) *remaining = 0.0;
    return Vec2::Zero();
  }
  std::size_t pick = waypoints.size() - 1;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if ((waypoints[i] - waypoints.front()).norm() >= lookahead) {
      pick = i;
      break;
    }
  }
  if (remaining) {
    double rest = 0.0;
    for (std::size_t i = pick + 1; i < waypoints.size(); ++i) {
      rest += (waypoints[i] - waypoints[i - 1]).norm();
    }
    *remaining = rest;
  }
  return waypoints[pick];
}

Navigator::Navigator(const FieldDims& field) : field_(field), planner_(core::GridPlannerConfig{}) {}

namespace {

Route straightRoute(const Vec2& start, const Vec2& target, core::PlanStatus status) {
  Route r;
  r.waypoints = {start, target};
  r.cells = r.waypoints;
  r.planned = false;
  r.status = status;
  return r;
}

}  // namespace

Route Navigator::route(const Vec2& start, const Vec2& target,
                       const std::vector<ObstacleView>& obstacles,
                       const std::vector<core::CircleObstacle>& keep_out) {
  std::vector<core::CircleObstacle> all = keep_out;
  for (const ObstacleView& o : obstacles) all.push_back({o.position, std::max(o.radius, 0.0)});
  const double hl = field_.length / 2.0;
  const double hw = field_.width / 2.0;
  const Vec2 goal(std::clamp(target.x(), -hl, hl), std::clamp(target.y(), -hw, hw));
  if (!start.allFinite() || !goal.allFinite()) {
    return straightRoute(start, target, core::PlanStatus::kUnreachable);
  }
  try {
    const core::FieldMap map(field_.length, field_.width, goal, std::move(all));
    core::PlanResult plan = planner_.plan(map, start);
    if (!plan.ok() || plan.waypoints.size() < 2) {
      return straightRoute(start, target, plan.status);
    }
    const core::ForbiddenZone zone(map, planner_.config().potential);
    Route r;
    r.waypoints = core::simplifyPath(plan.waypoints, zone);
    r.cells = std::move(plan.waypoints);
    r.planned = true;
    r.status = plan.status;
    return r;
  } catch (const std::invalid_argument&) {
    // core rejected the query (inputs are validated before, so only an extreme value such as a
    // huge obstacle can get here): drive straight, bounded as always.
    return straightRoute(start, target, core::PlanStatus::kUnreachable);
  }
}

}  // namespace omni::tactics::play

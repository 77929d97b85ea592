#pragma once
// Navigator: collision-free routes on the field with core's grid planner over the potential
// field of ch. 7.5 (Table 7.1 parameters, 10 cm cells), for the robot centre (go-to) and for
// point E (dribbling).
//
// Obstacles are the world model's obstacles plus the behaviour's own keep-out discs (the ball
// while the robot walks around it, the 3 m circle of an opponent set piece). A query whose
// start or target lies in the forbidden zone, or that finds no route, falls back to the
// straight line (the caller still drives bounded), as does a query core rejects.
// The planned cell path is thinned with core's simplifyPath into a short polyline.

#include <optional>
#include <vector>

#include "core/planning/field_map.hpp"
#include "core/planning/grid_planner.hpp"
#include "tactics/play/situation.hpp"

namespace omni::tactics::play {

struct Route {
  std::vector<Vec2> waypoints;  ///< start first, target last (≥ 2 points unless start == target)
  std::vector<Vec2> cells;      ///< the raw cell path (planned routes; ch. 7.5.4 smooths it)
  bool planned = false;         ///< false: the straight fallback
  core::PlanStatus status = core::PlanStatus::kOk;
  double length() const;
  /// The first waypoint at least `lookahead` beyond the start along the route (the target
  /// when the route is shorter), and the remaining length after it.
  Vec2 carrot(double lookahead, double* remaining) const;
};

class Navigator {
 public:
  explicit Navigator(const FieldDims& field);

  /// A route from start to target around the obstacles and keep-out discs.
  Route route(const Vec2& start, const Vec2& target, const std::vector<ObstacleView>& obstacles,
              const std::vector<core::CircleObstacle>& keep_out = {});

 private:
  FieldDims field_;
  core::GridPlanner planner_;
};

}  // namespace omni::tactics::play

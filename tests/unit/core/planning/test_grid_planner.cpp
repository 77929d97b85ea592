#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/planning/field_map.hpp"
#include "core/planning/forbidden_zone.hpp"
#include "core/planning/grid_planner.hpp"
#include "core/planning/path_simplify.hpp"

namespace omni::core {
namespace {

// r_R + ε of Table 7.1; the safety distance to an obstacle is its radius plus this (7.32).
constexpr double kRobotPlusEps = 0.30 + 0.05;
constexpr double kCell = 0.10;

// Distance from c to the segment a–b, written independently of the library.
double distanceToSegment(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double ab = (b - a).norm();
  if (ab == 0.0) return (c - a).norm();
  const Vec2 u = (b - a) / ab;
  const double along = (c - a).dot(u);
  if (along <= 0.0) return (c - a).norm();
  if (along >= ab) return (c - b).norm();
  return std::abs(u.x() * (c - a).y() - u.y() * (c - a).x());
}

// Every waypoint and every segment keeps r_i + r_R + ε from each obstacle centre and r_R + ε
// from each border line (the field rectangle is convex, so the waypoints settle the borders).
void expectSafe(const std::vector<Vec2>& path, const FieldMap& map) {
  ASSERT_FALSE(path.empty());
  for (const Vec2& w : path) {
    EXPECT_LE(std::abs(w.x()), map.halfLength() - kRobotPlusEps + 1e-12) << w.transpose();
    EXPECT_LE(std::abs(w.y()), map.halfWidth() - kRobotPlusEps + 1e-12) << w.transpose();
    for (const CircleObstacle& o : map.obstacles()) {
      EXPECT_GE((w - o.centre).norm(), o.radius + kRobotPlusEps - 1e-9) << w.transpose();
    }
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (const CircleObstacle& o : map.obstacles()) {
      EXPECT_GE(distanceToSegment(path[i], path[i + 1], o.centre), o.radius + kRobotPlusEps - 1e-9)
          << "segment " << i << " from " << path[i].transpose() << " to " << path[i + 1].transpose();
    }
  }
}

// No point of the path occurs twice (the planner cuts the loops its searches make).
void expectNoRepeats(const std::vector<Vec2>& path) {
  std::vector<std::pair<double, double>> pts;
  for (const Vec2& w : path) pts.emplace_back(w.x(), w.y());
  std::sort(pts.begin(), pts.end());
  EXPECT_EQ(std::adjacent_find(pts.begin(), pts.end()), pts.end());
}

double pathLength(const std::vector<Vec2>& path) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) l += (path[i + 1] - path[i]).norm();
  return l;
}

double maxDeviationFromLine(const std::vector<Vec2>& path, const Vec2& a, const Vec2& b) {
  double m = 0.0;
  for (const Vec2& w : path) m = std::max(m, distanceToSegment(a, b, w));
  return m;
}

// Interior waypoints are centres of 8-connected cells: neighbours differ by at most one cell
// per axis, and never by nothing.
void expectCellSteps(const std::vector<Vec2>& path) {
  for (std::size_t i = 1; i + 2 < path.size(); ++i) {
    const Vec2 d = (path[i + 1] - path[i]).cwiseAbs();
    EXPECT_LE(d.maxCoeff(), kCell + 1e-9) << i;
    EXPECT_GT(d.maxCoeff(), kCell - 1e-9) << i;
  }
  // The two end legs join the exact points to the grid: at most a diagonal and a half.
  if (path.size() >= 2) {
    EXPECT_LE((path[1] - path[0]).norm(), 1.5 * std::sqrt(2.0) * kCell + 1e-9);
    EXPECT_LE((path[path.size() - 1] - path[path.size() - 2]).norm(), 1.5 * std::sqrt(2.0) * kCell + 1e-9);
  }
}

// A U of touching obstacles around the start, opening away from the target: the bottom of the
// U at x = +1 faces the target at +x, the arms run back to x = −1.
std::vector<CircleObstacle> uTrap() {
  std::vector<CircleObstacle> obs;
  for (double y = -1.5; y <= 1.5 + 1e-9; y += 0.5) obs.push_back({Vec2(1.0, y), 0.3});
  for (double x = 0.5; x >= -1.0 - 1e-9; x -= 0.5) {
    obs.push_back({Vec2(x, 1.5), 0.3});
    obs.push_back({Vec2(x, -1.5), 0.3});
  }
  return obs;
}

std::vector<CircleObstacle> ring(const Vec2& centre, double radius, int count) {
  std::vector<CircleObstacle> obs;
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * std::numbers::pi * k / count;
    obs.push_back({centre + radius * Vec2(std::cos(a), std::sin(a)), 0.3});
  }
  return obs;
}

TEST(GridPlanner, StraightPathsInFreeSpace) {
  GridPlanner planner;
  struct Case {
    Vec2 start, target;
  };
  for (const Case& c : {Case{Vec2(-6.0, 0.02), Vec2(6.0, 0.02)}, Case{Vec2(0.0, -5.0), Vec2(0.0, 5.0)},
                        Case{Vec2(-4.0, -4.0), Vec2(4.0, 4.0)}, Case{Vec2(5.0, -3.0), Vec2(-2.0, 4.0)}}) {
    const FieldMap map(kMslFieldLength, kMslFieldWidth, c.target);
    const PlanResult r = planner.plan(map, c.start);
    ASSERT_TRUE(r.ok()) << r.reason();
    EXPECT_EQ(r.waypoints.front(), c.start);
    EXPECT_EQ(r.waypoints.back(), c.target);
    // A cone has no local minimum; at most the cell next to the target ties with the target
    // cell (target on a cell border) and one expansion settles it.
    EXPECT_LE(r.expanded_cells, 1u);
    const double d = (c.target - c.start).norm();
    // Axis and diagonal lines: the cells' centres are at most half a cell off the line.
    EXPECT_LE(maxDeviationFromLine(r.waypoints, c.start, c.target), kCell / std::sqrt(2.0) + 1e-9);
    EXPECT_LE(pathLength(r.waypoints), d + 2 * kCell);
    expectSafe(r.waypoints, map);
    expectCellSteps(r.waypoints);
  }
}

TEST(GridPlanner, ObliquePathsInFreeSpaceAreNearlyStraight) {
  GridPlanner planner;
  const Vec2 start(-6.0, -3.0);
  for (double a = 0.05; a < 2 * std::numbers::pi; a += 0.37) {
    const Vec2 target = Vec2(1.0, 0.0) + 4.0 * Vec2(std::cos(a), std::sin(a));
    const FieldMap map(kMslFieldLength, kMslFieldWidth, target);
    const PlanResult r = planner.plan(map, start);
    ASSERT_TRUE(r.ok()) << r.reason();
    const double d = (target - start).norm();
    // An 8-connected descent along the rounded gradient direction: the detour stays within
    // the 8-connected length bound 1/cos(22.5°) of a straight line (plus the end legs) and the
    // path never strays far from the line.
    EXPECT_LE(pathLength(r.waypoints), d / std::cos(std::numbers::pi / 8) + 2 * kCell) << a;
    EXPECT_LE(maxDeviationFromLine(r.waypoints, start, target), 0.1 * d + kCell) << a;
    expectSafe(r.waypoints, map);
    expectCellSteps(r.waypoints);
    // With nothing in the way, thinning leaves the straight segment.
    const std::vector<Vec2> thin = simplifyPath(r.waypoints, ForbiddenZone(map));
    ASSERT_EQ(thin.size(), 2u);
    EXPECT_EQ(thin.front(), start);
    EXPECT_EQ(thin.back(), target);
  }
}

TEST(GridPlanner, EscapesAUShapedTrap) {
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.3), uTrap());
  const Vec2 start(0.0, 0.0);
  GridPlanner planner;
  const PlanResult r = planner.plan(map, start);
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_EQ(r.waypoints.front(), start);
  EXPECT_EQ(r.waypoints.back(), map.target());
  EXPECT_GE(r.searches, 1u);           // the descent alone sticks at the bottom of the U
  EXPECT_GT(r.expanded_cells, 100u);   // the search had to flood the inside of the U
  expectSafe(r.waypoints, map);
  expectCellSteps(r.waypoints);
  // The way out leads around an arm's end (x < −1 − μ).
  const auto leftmost = std::min_element(r.waypoints.begin(), r.waypoints.end(),
                                         [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
  EXPECT_LT(leftmost->x(), -1.0);
  expectNoRepeats(r.waypoints);
}

TEST(GridPlanner, GetsAroundASingleObstacleOnTheDirectLine) {
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(4.0, 0.0), {{Vec2(0.0, 0.0), 0.3}});
  GridPlanner planner;
  const PlanResult r = planner.plan(map, Vec2(-4.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason();
  EXPECT_GE(r.searches, 1u);  // the obstacle's barrier holds the descent in front of it
  expectSafe(r.waypoints, map);
  EXPECT_LE(pathLength(r.waypoints), 8.0 * 1.2);
}

TEST(GridPlanner, PassesANarrowGapButNeverAClosedOne) {
  GridPlanner planner;
  // Centres 1.50 m apart: 0.20 m between the safety discs, room for a 10 cm cell path.
  const FieldMap open(kMslFieldLength, kMslFieldWidth, Vec2(3.0, 0.0),
                      {{Vec2(0.0, 0.75), 0.3}, {Vec2(0.0, -0.75), 0.3}});
  PlanResult r = planner.plan(open, Vec2(-3.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason();
  expectSafe(r.waypoints, open);
  EXPECT_LE(pathLength(r.waypoints), 6.0 + 0.5);
  const bool through_gap = std::any_of(r.waypoints.begin(), r.waypoints.end(), [](const Vec2& w) {
    return std::abs(w.x()) < 0.06 && std::abs(w.y()) < 0.1;
  });
  EXPECT_TRUE(through_gap);
  // Centres 1.26 m apart: the discs overlap, the path goes around the pair.
  const FieldMap closed(kMslFieldLength, kMslFieldWidth, Vec2(3.0, 0.0),
                        {{Vec2(0.0, 0.63), 0.3}, {Vec2(0.0, -0.63), 0.3}});
  r = planner.plan(closed, Vec2(-3.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason();
  expectSafe(r.waypoints, closed);
  for (const Vec2& w : r.waypoints) {
    if (std::abs(w.x()) < 0.06) {
      EXPECT_GT(std::abs(w.y()), 1.2);
    }
  }
}

// Centres 1.398 m apart leave a 9.8 mm slit between the safety discs: the cell centres beside
// it clear both discs, but a step between them would not. The path must go around.
TEST(GridPlanner, DoesNotSqueezeThroughASlitNarrowerThanItsSteps) {
  GridPlanner planner;
  const FieldMap slit(kMslFieldLength, kMslFieldWidth, Vec2(3.0, 0.0),
                      {{Vec2(0.0, 0.699), 0.3}, {Vec2(0.0, -0.699), 0.3}});
  const PlanResult r = planner.plan(slit, Vec2(-3.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.reason();
  expectSafe(r.waypoints, slit);
}

// Point E right at the safety distance of an obstacle, all around it: the first and last legs,
// which join the exact points to the grid, must keep the distance too.
TEST(GridPlanner, EndsAtTheSafetyDistanceKeepItOnTheirFirstLeg) {
  GridPlanner planner;
  const Vec2 o(0.3, -0.2);
  const double mu = 0.30 + kRobotPlusEps + 1e-9;  // a rounding hair outside
  for (double a = 0.0; a < 2 * std::numbers::pi; a += 0.05) {
    const Vec2 on_edge = o + mu * Vec2(std::cos(a), std::sin(a));
    for (const Vec2& far : {Vec2(4.0, 1.0), Vec2(-3.0, -2.5), Vec2(0.5, 3.0)}) {
      const FieldMap map(kMslFieldLength, kMslFieldWidth, far, {{o, 0.3}});
      const PlanResult out = planner.plan(map, on_edge);
      ASSERT_TRUE(out.ok()) << a << ": " << out.reason();
      expectSafe(out.waypoints, map);
      const FieldMap back(kMslFieldLength, kMslFieldWidth, on_edge, {{o, 0.3}});
      const PlanResult in = planner.plan(back, far);
      ASSERT_TRUE(in.ok()) << a << ": " << in.reason();
      expectSafe(in.waypoints, back);
    }
  }
}

TEST(GridPlanner, EnclosedStartOrTargetHasNoPath) {
  GridPlanner planner;
  // 12 obstacles on a 1.2 m circle: 0.62 m apart, less than two safety distances (1.30 m).
  const FieldMap start_caged(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.0), ring(Vec2(-2.0, 1.0), 1.2, 12));
  PlanResult r = planner.plan(start_caged, Vec2(-2.0, 1.0));
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_NE(std::string(r.reason()).find("unreachable"), std::string::npos);

  const FieldMap target_caged(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.0), ring(Vec2(5.0, 0.0), 1.2, 12));
  r = planner.plan(target_caged, Vec2(-3.0, 0.0));
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
  EXPECT_TRUE(r.waypoints.empty());

  // A wall across the whole field cuts it in two.
  std::vector<CircleObstacle> wall;
  for (double y = -6.0; y <= 6.0; y += 0.5) wall.push_back({Vec2(1.0, y), 0.3});
  const FieldMap split(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.0), wall);
  r = planner.plan(split, Vec2(-5.0, 0.0));
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
  EXPECT_TRUE(r.waypoints.empty());
}

TEST(GridPlanner, ReportsEndsInsideTheForbiddenZone) {
  GridPlanner planner;
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.0), {{Vec2(0.0, 0.0), 0.3}});
  PlanResult r = planner.plan(map, Vec2(0.6, 0.0));  // 0.6 m < 0.65 m from the obstacle
  EXPECT_EQ(r.status, PlanStatus::kStartBlocked);
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_NE(std::string(r.reason()).find("start"), std::string::npos);
  r = planner.plan(map, Vec2(0.0, 5.8));  // 0.2 m from the top line
  EXPECT_EQ(r.status, PlanStatus::kStartBlocked);
  r = planner.plan(map, Vec2(12.0, 0.0));  // off the field
  EXPECT_EQ(r.status, PlanStatus::kStartBlocked);
  const FieldMap near_line(kMslFieldLength, kMslFieldWidth, Vec2(8.8, 0.0));
  r = planner.plan(near_line, Vec2(0.0, 0.0));
  EXPECT_EQ(r.status, PlanStatus::kTargetBlocked);
  EXPECT_TRUE(r.waypoints.empty());
  EXPECT_NE(std::string(r.reason()).find("target"), std::string::npos);
  // Exactly at the safety distance is allowed.
  const PlanResult edge = planner.plan(map, Vec2(-0.65, 0.0));
  EXPECT_TRUE(edge.ok()) << edge.reason();
}

TEST(GridPlanner, IsDeterministic) {
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.3), uTrap());
  const Vec2 start(0.0, 0.0);
  GridPlanner a;
  GridPlanner b;
  const PlanResult first = a.plan(map, start);
  // Queries in between (another field size and another world) must leave no trace.
  (void)a.plan(FieldMap(kLabFieldLength, kLabFieldWidth, Vec2(1.0, 1.0)), Vec2(-1.0, -1.0));
  (void)a.plan(FieldMap(kMslFieldLength, kMslFieldWidth, Vec2(-5.0, 2.0), ring(Vec2(0, 0), 2.0, 9)),
               Vec2(4.0, -1.0));
  const PlanResult again = a.plan(map, start);
  const PlanResult fresh = b.plan(map, start);
  ASSERT_TRUE(first.ok());
  for (const PlanResult* r : {&again, &fresh}) {
    ASSERT_EQ(r->waypoints.size(), first.waypoints.size());
    EXPECT_EQ(std::memcmp(r->waypoints.data(), first.waypoints.data(),
                          first.waypoints.size() * sizeof(Vec2)),
              0);
    EXPECT_EQ(r->searches, first.searches);
    EXPECT_EQ(r->expanded_cells, first.expanded_cells);
  }
}

TEST(GridPlanner, LabExperimentWithCrossingObstacles) {
  // Ch. 7.5.4: 5.1 × 4.2 m field, obstacles across the line from the ball to the target.
  GridPlanner planner;
  const Vec2 target(1.8, 1.0);
  const Vec2 start(-1.8, -1.2);
  for (double s = -0.5; s <= 0.5; s += 0.1) {  // obstacles at points of their 1 m track
    const FieldMap map(kLabFieldLength, kLabFieldWidth, target,
                       {{Vec2(0.0 + s, -0.2 - s), 0.3}, {Vec2(1.0 - s, 0.2 + s), 0.3}});
    const PlanResult r = planner.plan(map, start);
    ASSERT_TRUE(r.ok()) << s << ": " << r.reason();
    EXPECT_EQ(r.waypoints.back(), target);
    expectSafe(r.waypoints, map);
  }
}

TEST(GridPlanner, RandomWorldsGiveSafePathsOrAReason) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> ux(-8.5, 8.5), uy(-5.5, 5.5), ur(0.2, 0.4);
  GridPlanner planner;
  int ok = 0;
  for (int k = 0; k < 300; ++k) {
    std::vector<CircleObstacle> obs;
    for (int i = 0; i < 8; ++i) obs.push_back({Vec2(ux(rng), uy(rng)), ur(rng)});
    const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(ux(rng), uy(rng)), obs);
    const Vec2 start(ux(rng), uy(rng));
    const PlanResult r = planner.plan(map, start);
    const ForbiddenZone zone(map);
    if (zone.contains(start)) {
      EXPECT_EQ(r.status, PlanStatus::kStartBlocked);
    } else if (zone.contains(map.target())) {
      EXPECT_EQ(r.status, PlanStatus::kTargetBlocked);
    }
    if (!r.ok()) {
      EXPECT_TRUE(r.waypoints.empty());
      continue;
    }
    ++ok;
    EXPECT_EQ(r.waypoints.front(), start);
    EXPECT_EQ(r.waypoints.back(), map.target());
    expectSafe(r.waypoints, map);
    expectCellSteps(r.waypoints);
    expectNoRepeats(r.waypoints);
    const std::vector<Vec2> thin = simplifyPath(r.waypoints, zone);
    expectSafe(thin, map);
    EXPECT_LE(pathLength(thin), pathLength(r.waypoints) + 1e-9);
  }
  EXPECT_GT(ok, 150);
}

TEST(GridPlanner, StartAtTheTargetGivesOnePoint) {
  GridPlanner planner;
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(1.23, -0.45));
  const PlanResult r = planner.plan(map, Vec2(1.23, -0.45));
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.waypoints.size(), 1u);
  EXPECT_EQ(r.waypoints[0], map.target());
}

TEST(GridPlanner, RejectsInvalidInput) {
  GridPlannerConfig bad;
  bad.cell_size = 0.0;
  EXPECT_THROW(GridPlanner{bad}, std::invalid_argument);
  bad.cell_size = std::numeric_limits<double>::infinity();
  EXPECT_THROW(GridPlanner{bad}, std::invalid_argument);
  GridPlannerConfig bad_potential;
  bad_potential.potential.border_influence = 0.2;
  EXPECT_THROW(GridPlanner{bad_potential}, std::invalid_argument);
  GridPlanner planner;
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(1.0, 0.0));
  EXPECT_THROW(planner.plan(map, Vec2(std::nan(""), 0.0)), std::invalid_argument);
  GridPlannerConfig tiny;
  tiny.cell_size = 1e-4;  // 2·10¹⁰ cells
  GridPlanner too_fine(tiny);
  EXPECT_THROW(too_fine.plan(map, Vec2(0.0, 0.0)), std::invalid_argument);
}

TEST(SimplifyPath, KeepsEndsAndClearanceAndDropsDetours) {
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(5.0, 0.3), uTrap());
  GridPlanner planner;
  const PlanResult r = planner.plan(map, Vec2(0.0, 0.0));
  ASSERT_TRUE(r.ok());
  const ForbiddenZone zone(map);
  const std::vector<Vec2> thin = simplifyPath(r.waypoints, zone);
  EXPECT_LT(thin.size(), r.waypoints.size() / 4);
  EXPECT_GE(thin.size(), 3u);  // the U is in the way of any single segment
  EXPECT_EQ(thin.front(), r.waypoints.front());
  EXPECT_EQ(thin.back(), r.waypoints.back());
  // A subsequence of the input, in order.
  std::size_t j = 0;
  for (const Vec2& w : thin) {
    while (j < r.waypoints.size() && r.waypoints[j] != w) ++j;
    ASSERT_LT(j, r.waypoints.size());
  }
  expectSafe(thin, map);
  EXPECT_LT(pathLength(thin), pathLength(r.waypoints));
  // Short inputs come back unchanged.
  const std::vector<Vec2> two{Vec2(0, 0), Vec2(1, 1)};
  EXPECT_EQ(simplifyPath(two, zone), two);
}

TEST(ForbiddenZone, MatchesTheSafetyDistances) {
  const FieldMap map(kMslFieldLength, kMslFieldWidth, Vec2(0.0, 0.0), {{Vec2(2.0, 0.0), 0.5}});
  const ForbiddenZone zone(map);
  EXPECT_NEAR(zone.obstacleMinDistance(0), 0.5 + kRobotPlusEps, 1e-15);
  EXPECT_NEAR(zone.borderMinDistance(), kRobotPlusEps, 1e-15);
  EXPECT_TRUE(zone.contains(Vec2(2.0 - 0.84, 0.0)));
  EXPECT_FALSE(zone.contains(Vec2(2.0 - 0.86, 0.0)));
  EXPECT_TRUE(zone.contains(Vec2(8.7, 0.0)));
  EXPECT_FALSE(zone.contains(Vec2(8.6, 0.0)));
  // A segment whose ends are clear but which passes through the disc.
  EXPECT_FALSE(zone.segmentClear(Vec2(1.2, -1.0), Vec2(1.2, 1.0)));
  EXPECT_TRUE(zone.segmentClear(Vec2(1.1, -1.0), Vec2(1.1, 1.0)));
  EXPECT_FALSE(zone.segmentClear(Vec2(0.0, 0.0), Vec2(9.5, 5.0)));
}

}  // namespace
}  // namespace omni::core

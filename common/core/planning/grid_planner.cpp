#include "core/planning/grid_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace omni::core {
namespace {

// The 8 neighbours, counter-clockwise from +x; this order breaks every tie.
struct Step {
  int dc;
  int dr;
  double ux;  // unit direction
  double uy;
};
constexpr double kDiag = 0.70710678118654752440;
constexpr std::array<Step, 8> kSteps{{{1, 0, 1.0, 0.0},
                                      {1, 1, kDiag, kDiag},
                                      {0, 1, 0.0, 1.0},
                                      {-1, 1, -kDiag, kDiag},
                                      {-1, 0, -1.0, 0.0},
                                      {-1, -1, -kDiag, -kDiag},
                                      {0, -1, 0.0, -1.0},
                                      {1, -1, kDiag, -kDiag}}};

// Keeps the grid's free-cell distance a hair above the exact bound of the segment argument,
// so that rounding cannot put a path segment a few ulps inside μ.
constexpr double kClearanceSlack = 1e-9;

}  // namespace

const char* describe(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "path found";
    case PlanStatus::kStartBlocked:
      return "start lies in the forbidden zone (closer than r_R + r_O + epsilon to an obstacle "
             "centre, or closer than r_R + epsilon to the field border)";
    case PlanStatus::kTargetBlocked:
      return "target lies in the forbidden zone (closer than r_R + r_O + epsilon to an obstacle "
             "centre, or closer than r_R + epsilon to the field border)";
    case PlanStatus::kUnreachable:
      return "target unreachable: no collision-free grid path joins start and target";
  }
  return "unknown plan status";
}

GridPlanner::GridPlanner(const GridPlannerConfig& config) : config_(config) {
  if (!std::isfinite(config.cell_size) || config.cell_size <= 0.0) {
    throw std::invalid_argument("GridPlannerConfig: cell_size must be finite and > 0 m");
  }
  validate(config.potential);
}

void GridPlanner::prepareGrid(const FieldMap& map) {
  if (grid_ && grid_length_ == map.length() && grid_width_ == map.width()) return;
  grid_.emplace(map.length(), map.width(), config_.cell_size);
  grid_length_ = map.length();
  grid_width_ = map.width();
  const std::size_t n = grid_->size();
  potential_.assign(n, 0.0);
  free_.assign(n, 0);
  parent_.assign(n, -1);
  seen_.assign(n, 0);
  path_pos_.assign(n, 0);
  stamp_ = 0;
}

void GridPlanner::markFreeCells(const ForbiddenZone& zone) {
  const CellGrid& g = *grid_;
  std::fill(free_.begin(), free_.end(), std::uint8_t{0});
  int c0, c1, r0, r1;
  g.colsWithin(-zone.freeHalfLength(), zone.freeHalfLength(), c0, c1);
  g.rowsWithin(-zone.freeHalfWidth(), zone.freeHalfWidth(), r0, r1);
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) free_[static_cast<std::size_t>(g.index(col, row))] = 1;
  }
  const double h_sq = 0.5 * g.cellSize() * g.cellSize();
  for (std::size_t i = 0; i < zone.obstacleCount(); ++i) {
    const double mu = zone.obstacleMinDistance(i) + kClearanceSlack;
    const double r_sq = mu * mu + h_sq;
    const double r = std::sqrt(r_sq);
    const Vec2& o = zone.obstacleCentre(i);
    int oc0, oc1, or0, or1;
    g.colsWithin(o.x() - r, o.x() + r, oc0, oc1);
    g.rowsWithin(o.y() - r, o.y() + r, or0, or1);
    for (int row = or0; row <= or1; ++row) {
      for (int col = oc0; col <= oc1; ++col) {
        if ((g.centre(col, row) - o).squaredNorm() < r_sq) {
          free_[static_cast<std::size_t>(g.index(col, row))] = 0;
        }
      }
    }
  }
}

int GridPlanner::attach(const Vec2& p, const ForbiddenZone& zone) const {
  const CellGrid& g = *grid_;
  const Cell c = g.cellOf(p);
  auto usable = [&](int col, int row) {
    if (!g.inside(col, row)) return false;
    const int idx = g.index(col, row);
    return free_[static_cast<std::size_t>(idx)] != 0 && zone.segmentClear(p, g.centre(idx));
  };
  if (usable(c.col, c.row)) return g.index(c.col, c.row);
  for (const Step& s : kSteps) {
    if (usable(c.col + s.dc, c.row + s.dr)) return g.index(c.col + s.dc, c.row + s.dr);
  }
  return -1;
}

void GridPlanner::nextStamp() {
  if (++stamp_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0u);
    stamp_ = 1;
  }
}

void GridPlanner::appendCell(int cell) {
  const auto pos = static_cast<std::size_t>(path_pos_[static_cast<std::size_t>(cell)]);
  if (pos < cells_.size() && cells_[pos] == cell) {
    cells_.resize(pos + 1);  // back on the path: cut the loop
    return;
  }
  path_pos_[static_cast<std::size_t>(cell)] = static_cast<std::int32_t>(cells_.size());
  cells_.push_back(cell);
}

int GridPlanner::directedNeighbour(int cell) const {
  const CellGrid& g = *grid_;
  const Cell c = g.cell(cell);
  const Vec2 down = -gridGradient(g, potential_, c.col, c.row);
  if (down.x() == 0.0 && down.y() == 0.0) return -1;
  std::size_t best = 0;
  double best_dot = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < kSteps.size(); ++k) {
    const double dot = down.x() * kSteps[k].ux + down.y() * kSteps[k].uy;
    if (dot > best_dot) {
      best_dot = dot;
      best = k;
    }
  }
  const int col = c.col + kSteps[best].dc;
  const int row = c.row + kSteps[best].dr;
  if (!g.inside(col, row)) return -1;
  const int next = g.index(col, row);
  const auto n = static_cast<std::size_t>(next);
  if (free_[n] == 0 || !(potential_[n] < potential_[static_cast<std::size_t>(cell)])) return -1;
  return next;
}

bool GridPlanner::bestFirstEscape(int minimum, int target_cell, std::size_t& expanded) {
  const CellGrid& g = *grid_;
  // Min-heap on (potential, index): the fixed tie rule keeps the search deterministic.
  auto after = [](const HeapEntry& a, const HeapEntry& b) {
    return a.potential > b.potential || (a.potential == b.potential && a.cell > b.cell);
  };
  nextStamp();
  const double floor_potential = potential_[static_cast<std::size_t>(minimum)];
  heap_.clear();
  heap_.push_back({floor_potential, minimum});
  seen_[static_cast<std::size_t>(minimum)] = stamp_;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), after);
    const HeapEntry e = heap_.back();
    heap_.pop_back();
    ++expanded;
    const Cell c = g.cell(e.cell);
    for (const Step& s : kSteps) {
      const int col = c.col + s.dc;
      const int row = c.row + s.dr;
      if (!g.inside(col, row)) continue;
      const int next = g.index(col, row);
      const auto n = static_cast<std::size_t>(next);
      if (free_[n] == 0 || seen_[n] == stamp_) continue;
      seen_[n] = stamp_;
      parent_[n] = e.cell;
      if (next == target_cell || potential_[n] < floor_potential) {
        chain_.clear();
        for (int x = next; x != minimum; x = parent_[static_cast<std::size_t>(x)]) {
          chain_.push_back(x);
        }
        for (auto it = chain_.rbegin(); it != chain_.rend(); ++it) appendCell(*it);
        return true;
      }
      heap_.push_back({potential_[n], next});
      std::push_heap(heap_.begin(), heap_.end(), after);
    }
  }
  return false;
}

bool GridPlanner::descend(int start_cell, int target_cell, PlanResult& result) {
  cells_.clear();
  appendCell(start_cell);
  int cur = start_cell;
  while (cur != target_cell) {
    const int next = directedNeighbour(cur);
    if (next >= 0) {
      appendCell(next);
    } else {
      ++result.searches;
      if (!bestFirstEscape(cur, target_cell, result.expanded_cells)) return false;
    }
    cur = cells_.back();
  }
  return true;
}

PlanResult GridPlanner::plan(const FieldMap& map, const Vec2& start) {
  if (!start.allFinite()) throw std::invalid_argument("GridPlanner::plan: start must be finite");
  prepareGrid(map);
  PlanResult result;
  const ForbiddenZone zone(map, config_.potential);
  if (zone.contains(start)) {
    result.status = PlanStatus::kStartBlocked;
    return result;
  }
  if (zone.contains(map.target())) {
    result.status = PlanStatus::kTargetBlocked;
    return result;
  }
  const PotentialField field(map, config_.potential);
  field.sample(*grid_, potential_);
  markFreeCells(zone);

  const int start_cell = attach(start, zone);
  const int target_cell = attach(map.target(), zone);
  if (start_cell < 0 || target_cell < 0 || !descend(start_cell, target_cell, result)) {
    result.status = PlanStatus::kUnreachable;
    return result;
  }

  std::vector<Vec2>& wp = result.waypoints;
  wp.reserve(cells_.size() + 2);
  wp.push_back(start);
  for (const std::int32_t c : cells_) wp.push_back(grid_->centre(c));
  wp.push_back(map.target());
  // The end cells' centres are detours of up to half a cell; drop them where the direct
  // segment is clear.
  if (wp.size() >= 3 && zone.segmentClear(wp[0], wp[2])) wp.erase(wp.begin() + 1);
  if (wp.size() >= 3 && zone.segmentClear(wp[wp.size() - 3], wp.back())) wp.erase(wp.end() - 2);
  wp.erase(std::unique(wp.begin(), wp.end()), wp.end());
  result.status = PlanStatus::kOk;
  return result;
}

}  // namespace omni::core

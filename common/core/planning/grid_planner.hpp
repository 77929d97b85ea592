#pragma once
// The grid-based planner of ch. 7.5.3: the field is cut into square cells, the potential P of
// (7.38) is sampled at their centres, and the path descends it cell by cell from the start
// (point E's position, ch. 7.5.4) to the target; a best-first search over the cells' potential
// lifts it out of every local minimum. The result is the raw, square-edged cell path that the
// m-point averaging of ch. 7.5.4 smooths.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/planning/cell_grid.hpp"
#include "core/planning/field_map.hpp"
#include "core/planning/forbidden_zone.hpp"
#include "core/planning/potential_field.hpp"

namespace omni::core {

/// Planner settings: cell size (α of ch. 7.5.3, see gridGradient) and the potential's
/// parameters (Table 7.1 by default).
struct GridPlannerConfig {
  double cell_size = 0.10;  ///< [m]
  PotentialParams potential{};
};

/// Outcome of one query.
enum class PlanStatus {
  kOk,             ///< a path was found
  kStartBlocked,   ///< the start lies in the forbidden zone
  kTargetBlocked,  ///< the target lies in the forbidden zone
  kUnreachable,    ///< no collision-free path joins start and target at this cell size
};

/// A sentence naming the reason for a status.
const char* describe(PlanStatus status);

/// Waypoints from the start to the target [m] (empty unless ok()), plus search statistics.
struct PlanResult {
  PlanStatus status = PlanStatus::kUnreachable;
  /// Starts at the exact start and ends at the exact target; in between the centres of the
  /// visited cells (8-connected neighbours). A single point when start equals target.
  std::vector<Vec2> waypoints;
  std::size_t searches = 0;        ///< best-first searches started (local minima met)
  std::size_t expanded_cells = 0;  ///< cells taken from the search queue, all searches together

  bool ok() const { return status == PlanStatus::kOk; }
  const char* reason() const { return describe(status); }
};

/// The planner. It keeps its per-cell buffers between queries so that a query allocates only
/// its result and a few per-obstacle records; the same input always gives the same output
/// (ties are broken by a fixed neighbour order and by cell index).
///
/// Search, as read from ch. 7.5.3: from the current cell take the 8-neighbour closest in
/// direction to −grad of gridGradient; move there when it is free and has a lower potential.
/// Otherwise the cell counts as a local minimum and a best-first search starts from it: cells
/// are taken in order of potential (ties: lower index first) and their free neighbours queued,
/// until a neighbour with a potential below the minimum's, or the target cell, is found; the
/// search path to it is appended and the descent goes on. Each step and each search ends
/// strictly lower than where it started, so the potential of the current cell only falls and
/// the planner terminates; a search that finds nothing lower has flooded its whole connected
/// free region, so "unreachable" is only reported when the target is not in it. Where the appended path returns
/// to a cell already on it, the loop is cut out, so the path never repeats a cell.
///
/// Free cells: inside the field shrunk by μ_B and at least √(μ_O,i² + h²) from every obstacle
/// centre, with h = cell/√2 half a diagonal step. A straight step between two free neighbours
/// is at most 2h long, and a segment of half-length h whose ends both keep √(μ² + h²) from a
/// point keeps μ from it everywhere, so every segment of the path keeps μ_O,i (the rectangle
/// part is convex). The start and the target attach to their own cell, or to the first
/// neighbour in fixed order that is free and reachable by a clear segment.
class GridPlanner {
 public:
  /// Throws std::invalid_argument when cell_size is not finite and > 0 or the potential's
  /// parameters fail validate().
  explicit GridPlanner(const GridPlannerConfig& config = {});

  /// A path from `start` to map.target(). Throws std::invalid_argument when start is not
  /// finite or the field needs more than kMaxGridCells cells at this cell size.
  PlanResult plan(const FieldMap& map, const Vec2& start);

  const GridPlannerConfig& config() const { return config_; }

 private:
  void prepareGrid(const FieldMap& map);
  void markFreeCells(const ForbiddenZone& zone);
  int attach(const Vec2& p, const ForbiddenZone& zone) const;
  bool descend(int start_cell, int target_cell, PlanResult& result);
  int directedNeighbour(int cell) const;
  bool bestFirstEscape(int minimum, int target_cell, std::size_t& expanded);
  void appendCell(int cell);
  void nextStamp();

  struct HeapEntry {
    double potential;
    std::int32_t cell;
  };

  GridPlannerConfig config_;
  std::optional<CellGrid> grid_;
  double grid_length_ = 0.0;
  double grid_width_ = 0.0;
  // Per-cell buffers, sized with the grid and reused by every query.
  std::vector<double> potential_;
  std::vector<std::uint8_t> free_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> seen_;      // == stamp_ when reached by the current search
  std::vector<std::int32_t> path_pos_;   // index in cells_, valid when cells_[pos] == cell
  std::uint32_t stamp_ = 0;
  std::vector<std::int32_t> cells_;      // current cell path
  std::vector<std::int32_t> chain_;      // one search's path, target end first
  std::vector<HeapEntry> heap_;
};

}  // namespace omni::core

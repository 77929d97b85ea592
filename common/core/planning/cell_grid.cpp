#include "core/planning/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omni::core {
namespace {

// Cells per side; the small slack keeps an exact multiple (18 m / 0.1 m) from gaining a cell
// through rounding of the division.
int cellsAlong(double extent, double cell) {
  return std::max(1, static_cast<int>(std::ceil(extent / cell - 1e-9)));
}

void centresWithin(double lo, double hi, double origin, double cell, int count, int& first,
                   int& last) {
  // Centre of index k is origin + (k + 0.5)·cell; solve for the k whose centres lie in [lo, hi].
  const double kf = std::ceil((lo - origin) / cell - 0.5);
  const double kl = std::floor((hi - origin) / cell - 0.5);
  first = static_cast<int>(std::clamp(kf, 0.0, static_cast<double>(count)));
  last = static_cast<int>(std::clamp(kl, -1.0, static_cast<double>(count - 1)));
  // Rounding in the divisions may put a boundary centre on the wrong side; settle it exactly.
  while (first < count && origin + (first + 0.5) * cell < lo) ++first;
  while (first > 0 && origin + (first - 0.5) * cell >= lo) --first;
  while (last >= 0 && origin + (last + 0.5) * cell > hi) --last;
  while (last + 1 < count && origin + (last + 1.5) * cell <= hi) ++last;
}

}  // namespace

CellGrid::CellGrid(double length, double width, double cell_size) {
  if (!std::isfinite(length) || length <= 0.0) {
    throw std::invalid_argument("CellGrid: length must be finite and > 0 m");
  }
  if (!std::isfinite(width) || width <= 0.0) {
    throw std::invalid_argument("CellGrid: width must be finite and > 0 m");
  }
  if (!std::isfinite(cell_size) || cell_size <= 0.0) {
    throw std::invalid_argument("CellGrid: cell_size must be finite and > 0 m");
  }
  const double cols = std::ceil(length / cell_size - 1e-9);
  const double rows = std::ceil(width / cell_size - 1e-9);
  if (cols * rows > static_cast<double>(kMaxGridCells)) {
    throw std::invalid_argument("CellGrid: cell_size too small, the grid would exceed kMaxGridCells");
  }
  cols_ = cellsAlong(length, cell_size);
  rows_ = cellsAlong(width, cell_size);
  cell_ = cell_size;
  x0_ = -0.5 * cols_ * cell_size;
  y0_ = -0.5 * rows_ * cell_size;
}

Cell CellGrid::cellOf(const Vec2& p) const {
  const double c = std::floor((p.x() - x0_) / cell_);
  const double r = std::floor((p.y() - y0_) / cell_);
  return {static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cols_ - 1))),
          static_cast<int>(std::clamp(r, 0.0, static_cast<double>(rows_ - 1)))};
}

void CellGrid::colsWithin(double lo, double hi, int& first, int& last) const {
  centresWithin(lo, hi, x0_, cell_, cols_, first, last);
}

void CellGrid::rowsWithin(double lo, double hi, int& first, int& last) const {
  centresWithin(lo, hi, y0_, cell_, rows_, first, last);
}

Vec2 gridGradient(const CellGrid& grid, std::span<const double> potential, int col, int row) {
  const double alpha = grid.cellSize();
  const int cl = std::max(col - 1, 0);
  const int cr = std::min(col + 1, grid.cols() - 1);
  const int rb = std::max(row - 1, 0);
  const int rt = std::min(row + 1, grid.rows() - 1);
  const double dx = (potential[grid.index(cr, row)] - potential[grid.index(cl, row)]);
  const double dy = (potential[grid.index(col, rt)] - potential[grid.index(col, rb)]);
  // Spans are 2α inside the grid and α at its edge (0 on a one-cell-wide grid: no slope).
  const double sx = (cr - cl) * alpha;
  const double sy = (rt - rb) * alpha;
  return {sx > 0.0 ? dx / sx : 0.0, sy > 0.0 ? dy / sy : 0.0};
}

}  // namespace omni::core

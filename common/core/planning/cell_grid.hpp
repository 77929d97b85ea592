#pragma once
// The square cells of the grid-based planner (ch. 7.5.3) over a field centred at the origin,
// and the grid's central-difference gradient.

#include <cstddef>
#include <span>

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Column and row of one grid cell; column grows with x, row with y.
struct Cell {
  int col = 0;
  int row = 0;
};

/// Largest grid accepted, so that a tiny cell size cannot ask for gigabytes.
inline constexpr std::size_t kMaxGridCells = std::size_t{1} << 24;

/// A cols × rows grid of square cells covering a length × width rectangle centred at the
/// origin. When the cell size does not divide the rectangle, the grid overhangs it equally on
/// both sides. Cells are stored row-major: index = row · cols + col.
class CellGrid {
 public:
  /// Throws std::invalid_argument unless length, width and cell_size are finite and > 0 and
  /// the grid has at most kMaxGridCells cells.
  CellGrid(double length, double width, double cell_size);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  std::size_t size() const { return static_cast<std::size_t>(cols_) * rows_; }
  double cellSize() const { return cell_; }

  bool inside(int col, int row) const { return col >= 0 && col < cols_ && row >= 0 && row < rows_; }
  int index(int col, int row) const { return row * cols_ + col; }
  Cell cell(int index) const { return {index % cols_, index / cols_}; }

  /// Centre of a cell in world coordinates [m].
  Vec2 centre(int col, int row) const { return {x0_ + (col + 0.5) * cell_, y0_ + (row + 0.5) * cell_}; }
  Vec2 centre(int index) const { const Cell c = cell(index); return centre(c.col, c.row); }
  /// x of a column's centres and y of a row's centres [m].
  double colX(int col) const { return x0_ + (col + 0.5) * cell_; }
  double rowY(int row) const { return y0_ + (row + 0.5) * cell_; }

  /// The cell containing p, clamped to the grid for points beyond it (p must be finite).
  Cell cellOf(const Vec2& p) const;
  /// Column range [first, last] whose centres lie within [lo, hi]; empty when first > last.
  void colsWithin(double lo, double hi, int& first, int& last) const;
  /// Row range [first, last] whose centres lie within [lo, hi]; empty when first > last.
  void rowsWithin(double lo, double hi, int& first, int& last) const;

 private:
  int cols_;
  int rows_;
  double cell_;
  double x0_;  // left edge of column 0
  double y0_;  // bottom edge of row 0
};

/// Gradient of a potential sampled on the grid at a cell (ch. 7.5.3, unnumbered):
/// grad(u, v) = 1/(2α) [P(u+1, v) − P(u−1, v), P(u, v+1) − P(u, v−1)]ᵀ.
/// Reading of α: the cell size. Table 7.1's α = 10 is the 10 cm cell in cm; a central
/// difference over two cells divides by twice the cell size, so in metres α = cellSize() and
/// the result approximates ∇P of (7.39) in the same units. At the grid's outer cells the
/// missing neighbour is replaced by the cell itself (one-sided difference over α).
/// `potential` holds one value per cell, row-major.
Vec2 gridGradient(const CellGrid& grid, std::span<const double> potential, int col, int row);

}  // namespace omni::core

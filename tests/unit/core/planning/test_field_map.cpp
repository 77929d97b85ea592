#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "core/planning/cell_grid.hpp"
#include "core/planning/field_map.hpp"

namespace omni::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(FieldMap, AcceptsTheMslAndLabFields) {
  const FieldMap msl(kMslFieldLength, kMslFieldWidth, Vec2(9.0, -6.0), {{Vec2(1.0, 2.0), 0.3}});
  EXPECT_DOUBLE_EQ(msl.halfLength(), 9.0);
  EXPECT_DOUBLE_EQ(msl.halfWidth(), 6.0);
  EXPECT_EQ(msl.obstacles().size(), 1u);
  const FieldMap lab(kLabFieldLength, kLabFieldWidth, Vec2(1.0, 1.0));
  EXPECT_TRUE(lab.contains(Vec2(2.55, -2.1)));  // corners belong to the field
  EXPECT_FALSE(lab.contains(Vec2(2.56, 0.0)));
  EXPECT_FALSE(lab.contains(Vec2(0.0, -2.11)));
}

TEST(FieldMap, RejectsInvalidParameters) {
  const Vec2 g(0.0, 0.0);
  EXPECT_THROW(FieldMap(0.0, 12.0, g), std::invalid_argument);
  EXPECT_THROW(FieldMap(-18.0, 12.0, g), std::invalid_argument);
  EXPECT_THROW(FieldMap(18.0, kNaN, g), std::invalid_argument);
  EXPECT_THROW(FieldMap(18.0, 12.0, Vec2(9.5, 0.0)), std::invalid_argument);  // target outside
  EXPECT_THROW(FieldMap(18.0, 12.0, Vec2(kNaN, 0.0)), std::invalid_argument);
  EXPECT_THROW(FieldMap(18.0, 12.0, g, {{Vec2(1.0, 1.0), -0.1}}), std::invalid_argument);
  EXPECT_THROW(FieldMap(18.0, 12.0, g, {{Vec2(kNaN, 1.0), 0.3}}), std::invalid_argument);
  // An obstacle beyond the lines is legal: robots stand there.
  EXPECT_NO_THROW(FieldMap(18.0, 12.0, g, {{Vec2(9.5, 0.0), 0.3}}));
}

TEST(CellGrid, CoversTheFieldSymmetricallyWithoutAnExtraCell) {
  const CellGrid g(18.0, 12.0, 0.1);
  EXPECT_EQ(g.cols(), 180);
  EXPECT_EQ(g.rows(), 120);
  EXPECT_NEAR(g.colX(0), -8.95, 1e-12);
  EXPECT_NEAR(g.colX(179), 8.95, 1e-12);
  EXPECT_NEAR(g.rowY(0), -5.95, 1e-12);
  // 5.1 / 0.1 = 51 cells; 4.2 / 0.4 does not divide: 11 cells overhanging equally.
  const CellGrid lab(5.1, 4.2, 0.4);
  EXPECT_EQ(lab.cols(), 13);
  EXPECT_EQ(lab.rows(), 11);
  EXPECT_NEAR(lab.colX(0), -lab.colX(12), 1e-12);
  EXPECT_NEAR(lab.rowY(0), -lab.rowY(10), 1e-12);
}

TEST(CellGrid, CellOfFindsTheContainingCellAndClamps) {
  const CellGrid g(18.0, 12.0, 0.1);
  const Cell c = g.cellOf(Vec2(0.04, -0.04));
  EXPECT_EQ(c.col, 90);
  EXPECT_EQ(c.row, 59);
  EXPECT_LE((g.centre(c.col, c.row) - Vec2(0.04, -0.04)).cwiseAbs().maxCoeff(), 0.05 + 1e-12);
  const Cell far = g.cellOf(Vec2(100.0, -100.0));
  EXPECT_EQ(far.col, 179);
  EXPECT_EQ(far.row, 0);
  EXPECT_EQ(g.cell(g.index(17, 33)).col, 17);
  EXPECT_EQ(g.cell(g.index(17, 33)).row, 33);
}

TEST(CellGrid, RangesHoldExactlyTheCentresInside) {
  const CellGrid g(18.0, 12.0, 0.1);
  int first = 0, last = 0;
  g.colsWithin(-0.35, 0.35, first, last);  // centres at ±0.05, ±0.15, ±0.25 (±0.35 is ±0.3500…01)
  for (int c = 0; c < g.cols(); ++c) {
    const bool in = g.colX(c) >= -0.35 && g.colX(c) <= 0.35;
    EXPECT_EQ(in, c >= first && c <= last) << c;
  }
  g.rowsWithin(7.0, 8.0, first, last);  // beyond the grid: empty
  EXPECT_GT(first, last);
}

TEST(CellGrid, RejectsInvalidSizes) {
  EXPECT_THROW(CellGrid(18.0, 12.0, 0.0), std::invalid_argument);
  EXPECT_THROW(CellGrid(18.0, 12.0, -0.1), std::invalid_argument);
  EXPECT_THROW(CellGrid(18.0, 12.0, kNaN), std::invalid_argument);
  EXPECT_THROW(CellGrid(18.0, 12.0, 1e-4), std::invalid_argument);  // 2.16e10 cells
  EXPECT_THROW(CellGrid(0.0, 12.0, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

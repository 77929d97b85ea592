#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/planning/cell_grid.hpp"
#include "core/planning/field_map.hpp"
#include "core/planning/potential_field.hpp"

namespace omni::core {
namespace {

// Table 7.1, written out here so the tests do not lean on the code's defaults.
constexpr double kRhoT = 1e6;
constexpr double kRhoO = 4e5;
constexpr double kRhoB = 2e5;
constexpr double kMuO = 0.30 + 0.30 + 0.05;  // r_O + r_R + ε
constexpr double kMO = 0.80;
constexpr double kMuB = 0.30 + 0.05;  // r_R + ε
constexpr double kMB = 0.50;

FieldMap mslWith(const Vec2& target, std::vector<CircleObstacle> obstacles = {}) {
  return FieldMap(kMslFieldLength, kMslFieldWidth, target, std::move(obstacles));
}

TEST(PotentialParams, DefaultsAreTable71) {
  const PotentialParams p;
  EXPECT_EQ(p.target_gain, kRhoT);
  EXPECT_EQ(p.obstacle_gain, kRhoO);
  EXPECT_EQ(p.border_gain, kRhoB);
  EXPECT_EQ(p.robot_radius, 0.30);
  EXPECT_EQ(p.nominal_obstacle_radius, 0.30);
  EXPECT_EQ(p.safety_margin, 0.05);
  EXPECT_EQ(p.obstacle_influence, kMO);
  EXPECT_EQ(p.border_influence, kMB);
  EXPECT_NO_THROW(validate(p));
  EXPECT_NEAR(obstacleMinDistance(0.30, 0.30, 0.05), kMuO, 1e-15);
  EXPECT_NEAR(borderMinDistance(0.30, 0.05), kMuB, 1e-15);
  EXPECT_NEAR(obstacleInfluenceDistance(p, 0.30), kMO, 1e-15);
}

TEST(PotentialParams, RejectsInconsistentValues) {
  PotentialParams p;
  p.obstacle_influence = kMuO;  // M_O must exceed μ_O, else κ_O of (7.31) blows up
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = PotentialParams{};
  p.border_influence = 0.30;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = PotentialParams{};
  p.target_gain = 0.0;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = PotentialParams{};
  p.safety_margin = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = PotentialParams{};
  p.robot_radius = -0.3;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = PotentialParams{};
  p.obstacle_gain = 0.0;
  EXPECT_THROW(PotentialField(mslWith(Vec2::Zero()), p), std::invalid_argument);
  EXPECT_THROW(RepulsiveBarrier(1.0, 0.5, 0.5), std::invalid_argument);
  EXPECT_THROW(RepulsiveBarrier(1.0, 0.0, 0.5), std::invalid_argument);
}

// (7.30) with (7.31): a plateau ρ inside μ, continuous at μ and at M, and of the form
// a + b/‖d‖² in between (values collinear over 1/‖d‖²).
TEST(RepulsiveBarrier, IsContinuousAndInverseSquareInItsBand) {
  const RepulsiveBarrier b(kRhoO, kMuO, kMO);
  EXPECT_EQ(b.value(0.0), kRhoO);
  EXPECT_EQ(b.value(0.5 * kMuO * kMuO), kRhoO);
  EXPECT_NEAR(b.value(std::pow(kMuO + 1e-9, 2)), kRhoO, 1e-2);
  EXPECT_NEAR(b.value(std::pow(kMO - 1e-9, 2)), 0.0, 1e-2);
  EXPECT_EQ(b.value(kMO * kMO), 0.0);
  EXPECT_EQ(b.value(4.0), 0.0);
  const double d1 = 0.67, d2 = 0.72, d3 = 0.78;
  const double x1 = 1 / (d1 * d1), x2 = 1 / (d2 * d2), x3 = 1 / (d3 * d3);
  const double slope12 = (b.value(d2 * d2) - b.value(d1 * d1)) / (x2 - x1);
  const double slope23 = (b.value(d3 * d3) - b.value(d2 * d2)) / (x3 - x2);
  EXPECT_NEAR(slope12, slope23, 1e-9 * std::abs(slope12));
  double prev = b.value(kMuO * kMuO);
  for (double d = kMuO + 0.001; d < kMO; d += 0.001) {
    const double v = b.value(d * d);
    EXPECT_LT(v, prev) << d;
    prev = v;
  }
}

// The printed (7.33) carries an extra μ²; the gradient must be the derivative of the value.
TEST(RepulsiveBarrier, GradientIsTheDerivativeOfTheValue) {
  const RepulsiveBarrier b(kRhoO, kMuO, kMO);
  const double h = 1e-7;
  for (double d = kMuO + 0.005; d < kMO - 0.005; d += 0.01) {
    const Vec2 dir = Vec2(0.6, -0.8);
    const Vec2 p = d * dir;
    const double fd = -(b.value((p + h * dir).squaredNorm()) - b.value((p - h * dir).squaredNorm())) / (2 * h);
    const Vec2 g = b.negativeGradient(p);
    EXPECT_NEAR(g.dot(dir), fd, 1e-5 * std::abs(fd)) << d;
    EXPECT_NEAR(g.x() * dir.y() - g.y() * dir.x(), 0.0, 1e-9 * g.norm());  // radial
    EXPECT_GT(g.dot(dir), 0.0);                                               // outwards
  }
  EXPECT_EQ(b.negativeGradient(Vec2(0.1, 0.0)), Vec2::Zero());
  EXPECT_EQ(b.negativeGradient(Vec2::Zero()), Vec2::Zero());
  EXPECT_EQ(b.negativeGradient(Vec2(1.0, 0.0)), Vec2::Zero());
}

TEST(PotentialField, GlobalMinimumIsTheTarget) {
  const Vec2 g(2.0, -1.0);
  const PotentialField f(mslWith(g, {{Vec2(-3.0, 2.0), 0.3}, {Vec2(4.0, 0.5), 0.3},
                                     {Vec2(0.0, -4.0), 0.5}}));
  EXPECT_EQ(f.value(g), 0.0);
  for (double x = -9.0; x <= 9.0; x += 0.07) {
    for (double y = -6.0; y <= 6.0; y += 0.07) {
      const Vec2 p(x, y);
      ASSERT_GT(f.value(p), 0.0) << x << ", " << y;
      ASSERT_GE(f.value(p), kRhoT * (p - g).norm());  // repulsion never lowers P
    }
  }
}

TEST(PotentialField, RisesTowardsAnObstacle) {
  const Vec2 g(-5.0, 0.0);
  const Vec2 o(2.0, 1.0);
  const PotentialField with(mslWith(g, {{o, 0.3}}));
  const PotentialField without(mslWith(g));
  // Walk straight at the obstacle from several sides, including from behind it.
  for (const Vec2& dir : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0.6, -0.8)}) {
    double prev = -1.0;
    for (double d = 1.2; d >= 0.0; d -= 0.005) {
      const Vec2 p = o + d * dir;
      const double rep = with.value(p) - without.value(p);
      if (d > kMO + 1e-9) {
        EXPECT_NEAR(rep, 0.0, 1e-6);
      } else if (d < kMuO - 1e-9) {
        EXPECT_NEAR(rep, kRhoO, 1e-6);
      } else if (d < kMO - 1e-6) {
        EXPECT_GT(rep, prev) << d;
      }
      EXPECT_GE(rep, prev - 1e-6);
      prev = rep;
    }
  }
  // Moving away from the target towards an obstacle beyond it, the total P only rises.
  double prev = -1.0;
  for (double x = -5.0; x <= o.x(); x += 0.01) {
    const double v = with.value(Vec2(x, 1.0));
    EXPECT_GT(v, prev);
    prev = v;
  }
}

TEST(PotentialField, RisesTowardsTheBordersAndStaysHighBeyondThem) {
  const Vec2 g(0.0, 0.0);
  const PotentialField f(mslWith(g));
  auto repulsion = [&](const Vec2& p) { return f.value(p) - kRhoT * (p - g).norm(); };
  EXPECT_NEAR(repulsion(Vec2(0.0, 0.0)), 0.0, 1e-6);
  EXPECT_NEAR(repulsion(Vec2(9.0 - kMB - 1e-6, 0.0)), 0.0, 1e-2);
  EXPECT_NEAR(repulsion(Vec2(9.0 - kMuB - 1e-9, 0.0)), kRhoB, 1e-2);
  EXPECT_NEAR(repulsion(Vec2(9.0 - 0.1, 0.0)), kRhoB, 1e-6);
  EXPECT_NEAR(repulsion(Vec2(9.0, 0.0)), kRhoB, 1e-6);
  EXPECT_NEAR(repulsion(Vec2(11.0, 0.0)), kRhoB, 1e-6);   // beyond the line: still the plateau
  EXPECT_NEAR(repulsion(Vec2(0.0, -6.5)), kRhoB, 1e-6);
  EXPECT_NEAR(repulsion(Vec2(9.0, 6.0)), 2 * kRhoB, 1e-6);  // a corner: two lines
  double prev = -1.0;
  for (double s = 0.7; s >= 0.0; s -= 0.002) {  // s: distance to the top line
    const double rep = repulsion(Vec2(1.0, 6.0 - s));
    EXPECT_GE(rep, prev - 1e-6);
    if (s < kMB - 1e-6 && s > kMuB + 1e-6) {
      EXPECT_GT(rep, prev);
    }
    prev = rep;
  }
  // Moving away from a central target, P rises all the way to each border.
  prev = -1.0;
  for (double x = 0.0; x <= 9.0; x += 0.01) {
    const double v = f.value(Vec2(x, 0.0));
    EXPECT_GT(v, prev) << x;
    prev = v;
  }
}

TEST(PotentialField, NegativeGradientMatchesFiniteDifferences) {
  const FieldMap map = mslWith(Vec2(1.0, 2.0), {{Vec2(-1.0, 0.0), 0.3}, {Vec2(-0.2, 0.4), 0.3},
                                                {Vec2(7.0, -4.0), 0.4}});
  const PotentialField f(map);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-8.9, 8.9), uy(-5.9, 5.9);
  auto nearKink = [&](const Vec2& p) {
    if ((p - map.target()).norm() < 1e-3) return true;
    for (std::size_t i = 0; i < map.obstacles().size(); ++i) {
      const double d = (p - map.obstacles()[i].centre).norm();
      const RepulsiveBarrier& b = f.obstacleBarrier(i);
      if (std::abs(d - b.minDistance()) < 1e-3 || std::abs(d - b.maxDistance()) < 1e-3) return true;
    }
    for (double s : {9.0 - std::abs(p.x()), 6.0 - std::abs(p.y())}) {
      if (std::abs(s - kMuB) < 1e-3 || std::abs(s - kMB) < 1e-3) return true;
    }
    return false;
  };
  const double h = 1e-7;
  int checked = 0, in_band = 0;
  for (int k = 0; k < 4000; ++k) {
    // Half the samples near the obstacles, where the barriers act.
    Vec2 p(ux(rng), uy(rng));
    if (k % 2 == 0) p = Vec2(-0.6, 0.2) + 0.1 * p;
    if (nearKink(p)) continue;
    const Vec2 fd(-(f.value(p + Vec2(h, 0)) - f.value(p - Vec2(h, 0))) / (2 * h),
                  -(f.value(p + Vec2(0, h)) - f.value(p - Vec2(0, h))) / (2 * h));
    const Vec2 g = f.negativeGradient(p);
    ASSERT_NEAR((g - fd).norm(), 0.0, 1e-5 * std::max(1.0, fd.norm())) << p.transpose();
    ++checked;
    if (f.obstacleValue(p) > 0.0 && f.obstacleValue(p) < kRhoO) ++in_band;
  }
  EXPECT_GT(checked, 3500);
  EXPECT_GT(in_band, 100);
}

TEST(PotentialField, GradientPointsAwayFromANearbyObstacle) {
  const Vec2 o(0.0, 0.0);
  // Target straight behind the obstacle: attraction pulls into it, repulsion must win in the band.
  const PotentialField f(mslWith(Vec2(6.0, 0.0), {{o, 0.3}}));
  for (double d = kMuO + 0.01; d < 0.75; d += 0.01) {
    const Vec2 p = o + Vec2(-d, 0.0);
    const Vec2 g = f.negativeGradient(p);
    EXPECT_LT(g.x(), 0.0) << d;                          // away from the obstacle
    EXPECT_NEAR(g.y(), 0.0, 1e-9 * g.norm());
  }
  // From the side the descent direction has an outward component.
  for (double a = 0.3; a < 6.0; a += 0.4) {
    const Vec2 dir(std::cos(a), std::sin(a));
    const Vec2 p = o + 0.70 * dir;
    EXPECT_GT(f.negativeGradient(p).dot(dir), 0.0) << a;
  }
}

TEST(PotentialField, StaysFiniteAtItsSingularPoints) {
  const Vec2 o(1.0, 1.0);
  const PotentialField f(mslWith(Vec2(0.0, 0.0), {{o, 0.3}}));
  EXPECT_EQ(f.negativeGradient(Vec2(0.0, 0.0)), Vec2::Zero());  // the cone's tip
  EXPECT_TRUE(f.negativeGradient(o).allFinite());
  EXPECT_TRUE(std::isfinite(f.value(o)));
  EXPECT_TRUE(f.negativeGradient(Vec2(9.0, 6.0)).allFinite());
  EXPECT_TRUE(f.negativeGradient(Vec2(40.0, -30.0)).allFinite());
}

TEST(PotentialField, GridSamplesAreThePointValues) {
  const FieldMap map = mslWith(Vec2(3.0, -1.0), {{Vec2(-2.0, 1.0), 0.3}, {Vec2(8.8, 5.7), 0.3},
                                                 {Vec2(0.0, -9.0), 0.2}});
  const PotentialField f(map);
  const CellGrid grid(map.length(), map.width(), 0.1);
  std::vector<double> p;
  f.sample(grid, p);
  ASSERT_EQ(p.size(), grid.size());
  for (int row = 0; row < grid.rows(); ++row) {
    for (int col = 0; col < grid.cols(); ++col) {
      const double v = f.value(grid.centre(col, row));
      ASSERT_NEAR(p[static_cast<std::size_t>(grid.index(col, row))], v, 1e-9 * std::max(1.0, v));
    }
  }
}

// α read as the cell size: the grid gradient then approximates ∇P of (7.39) in the same units.
TEST(GridGradient, WithAlphaTheCellSizeApproximatesTheAnalyticGradient) {
  const FieldMap map = mslWith(Vec2(3.0, -1.0), {{Vec2(-2.0, 1.0), 0.3}});
  const PotentialField f(map);
  const CellGrid grid(map.length(), map.width(), 0.1);
  std::vector<double> p;
  f.sample(grid, p);
  for (const Vec2& q : {Vec2(-6.0, 3.0), Vec2(0.0, 0.0), Vec2(6.0, 4.0), Vec2(-2.0, 2.5)}) {
    const Cell c = grid.cellOf(q);
    const Vec2 centre = grid.centre(c.col, c.row);
    const Vec2 analytic = -f.negativeGradient(centre);
    const Vec2 grid_grad = gridGradient(grid, p, c.col, c.row);
    EXPECT_NEAR((grid_grad - analytic).norm(), 0.0, 0.05 * analytic.norm()) << q.transpose();
  }
}

TEST(GridGradient, IsOneSidedAtTheGridEdge) {
  const CellGrid grid(1.0, 1.0, 0.25);  // 4 × 4
  std::vector<double> p(grid.size());
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) p[static_cast<std::size_t>(grid.index(c, r))] = 3.0 * c - 2.0 * r;
  // A linear sample has slope 3/0.25 and −2/0.25 per metre everywhere, edges included.
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const Vec2 g = gridGradient(grid, p, c, r);
      EXPECT_NEAR(g.x(), 12.0, 1e-12);
      EXPECT_NEAR(g.y(), -8.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace omni::core

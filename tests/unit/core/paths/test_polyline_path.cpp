#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/paths/polyline_path.hpp"
#include "path_checks.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Vec2> circlePoints(int n, double radius, bool ccw = true, int count = -1) {
  std::vector<Vec2> pts;
  for (int i = 0; i < (count < 0 ? n : count); ++i) {
    pts.push_back(radius * unitVector((ccw ? 1.0 : -1.0) * 2 * kPi * i / n));
  }
  return pts;
}

// For evenly spaced points P_j = R·u(jφ) the mean of P_i … P_{i+m−1} is, by the geometric
// (Dirichlet) sum, R·D·u(iφ + ψ) with ψ = (m−1)φ/2 and D = sin(mφ/2)/(m·sin(φ/2)). In the
// frame of P_i's angle the smoothed tangent is then ∠(D cos ψ − 1, D sin ψ).
double expectedCircleTangent(int i, int n, int m) {
  const double phi = 2 * kPi / n, psi = (m - 1) * phi / 2;
  const double d = std::sin(m * phi / 2) / (m * std::sin(phi / 2));
  return wrapAngle(i * phi + std::atan2(d * std::sin(psi), d * std::cos(psi) - 1.0));
}

template <typename F>
void expectThrowsMentioning(F f, const std::string& word) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one mentioning '" << word << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}

TEST(PolylineSmoothing, SampledCircleGivesGainTimesTheAngularStep) {
  // Rotational symmetry: each smoothed tangent is the previous one turned by φ = 2π/n, so
  // c_i = k_c·φ at every waypoint, whatever the window (here the thesis' m = 10, k_c = 0.5).
  const int n = 72;
  const PolylinePath ring(circlePoints(n, 2.0), true);
  ASSERT_EQ(ring.vertices().size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const PathPoint& v = ring.vertices()[static_cast<std::size_t>(i)];
    EXPECT_NEAR(v.curvature, 0.5 * 2 * kPi / n, 1e-12) << i;
    EXPECT_NEAR(angleDiff(v.heading, expectedCircleTangent(i, n, 10)), 0.0, 1e-12) << i;
  }
  // Clockwise: the same magnitude, negative.
  const PolylinePath cw(circlePoints(n, 2.0, false), true, {10, 0.8});
  for (const PathPoint& v : cw.vertices()) EXPECT_NEAR(v.curvature, -0.8 * 2 * kPi / n, 1e-12);
}

TEST(PolylineSmoothing, CurvatureIsTheScaledAngleNotDividedBySpacing) {
  // Two circles of different radius sampled at the same angular step get the same c_i: the
  // thesis' c_i is an angle change times k_c, the geometric curvature only for k_c = spacing⁻¹.
  const PolylinePath small(circlePoints(36, 0.5), true), large(circlePoints(36, 3.0), true);
  EXPECT_NEAR(small.vertices()[5].curvature, large.vertices()[5].curvature, 1e-12);
  const double spacing = 2 * 3.0 * std::sin(kPi / 36);
  const PolylinePath geometric(circlePoints(36, 3.0), true, {10, 1.0 / spacing});
  EXPECT_NEAR(geometric.vertices()[7].curvature, 1.0 / 3.0, 2e-3);
}

TEST(PolylineSmoothing, OpenArcHasTheCircleValueWhereTheWindowIsFull) {
  const int n = 60, count = 30, m = 10;
  const PolylinePath arc(circlePoints(n, 1.5, true, count), false);
  const auto& v = arc.vertices();
  for (int i = 1; i + m <= count; ++i) {
    EXPECT_NEAR(v[static_cast<std::size_t>(i)].curvature, 0.5 * 2 * kPi / n, 1e-12) << i;
    EXPECT_NEAR(angleDiff(v[static_cast<std::size_t>(i)].heading, expectedCircleTangent(i, n, m)),
                0.0, 1e-12);
  }
  // The first point has no predecessor and takes its successor's value.
  EXPECT_DOUBLE_EQ(v[0].curvature, v[1].curvature);
  // The window shrinks towards the end; the last tangent is the last segment's direction.
  const Vec2 last = v[count - 1].position - v[count - 2].position;
  EXPECT_NEAR(angleDiff(v[count - 1].heading, std::atan2(last.y(), last.x())), 0.0, 1e-12);
  EXPECT_NEAR(angleDiff(v[count - 2].heading, std::atan2(last.y(), last.x())), 0.0, 1e-12);
  EXPECT_NEAR(v[count - 1].curvature, 0.0, 1e-12);
}

TEST(PolylineSmoothing, StraightWaypointsHaveZeroCurvatureAndTheLineDirection) {
  const double dir = std::atan2(-1.0, 2.0);
  std::vector<Vec2> pts;
  for (double t : {0.0, 0.1, 0.35, 0.4, 1.0, 1.05, 2.0}) pts.push_back(Vec2(1.0, 1.0) + t * Vec2(2, -1));
  const PolylinePath line(pts);
  for (const PathPoint& v : line.vertices()) {
    EXPECT_NEAR(v.curvature, 0.0, 1e-12);
    EXPECT_NEAR(angleDiff(v.heading, dir), 0.0, 1e-12);
  }
  for (double s = 0.0; s <= line.length(); s += 0.05) {
    EXPECT_NEAR(line.at(s).curvature, 0.0, 1e-12);
    EXPECT_NEAR(angleDiff(line.at(s).heading, dir), 0.0, 1e-12);
  }
  EXPECT_NEAR(line.length(), 2.0 * std::sqrt(5.0), 1e-12);
}

TEST(PolylineSmoothing, WindowOfTwoIsTheSegmentDirection) {
  const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 2}, {-1, 3}, {-2, 1}};
  const std::vector<double> t = smoothedTangents(pts, false, 2);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 d = pts[i + 1] - pts[i];
    EXPECT_NEAR(angleDiff(t[i], std::atan2(d.y(), d.x())), 0.0, 1e-12);
  }
}

TEST(PolylineSmoothing, FewerPointsThanTheWindowUseAllOfThem) {
  // A closed unit square with m = 10: every window is the four corners, the mean is the
  // centre, so each tangent points from its corner to the centre and turns by π/2 per corner.
  const PolylinePath square({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
  const auto& v = square.vertices();
  EXPECT_NEAR(v[0].heading, kPi / 4, 1e-12);
  EXPECT_NEAR(v[1].heading, 3 * kPi / 4, 1e-12);
  for (const PathPoint& p : v) EXPECT_NEAR(p.curvature, 0.5 * kPi / 2, 1e-12);
}

TEST(PolylineSmoothing, CurvatureWrapsTheTangentDifference) {
  // Tangents either side of ±π differ by a small turn, not by almost 2π.
  const std::vector<double> c = waypointCurvatures({kPi - 0.05, -kPi + 0.05}, false, 0.5);
  EXPECT_NEAR(c[1], 0.05, 1e-12);
}

TEST(PolylinePath, AtInterpolatesBetweenTheWaypointValues) {
  const PolylinePath ring(circlePoints(24, 1.0), true);
  const auto& v = ring.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const PathPoint& a = v[i];
    const PathPoint& b = v[(i + 1) % v.size()];
    const double seg = (b.position - a.position).norm();
    const PathPoint at_vertex = ring.at(a.s);
    EXPECT_NEAR((at_vertex.position - a.position).norm(), 0.0, 1e-12);
    EXPECT_NEAR(angleDiff(at_vertex.heading, a.heading), 0.0, 1e-12);
    EXPECT_NEAR(at_vertex.curvature, a.curvature, 1e-12);
    const PathPoint mid = ring.at(a.s + 0.5 * seg);
    EXPECT_NEAR((mid.position - 0.5 * (a.position + b.position)).norm(), 0.0, 1e-12);
    // Halfway through the shorter turn, also where the headings straddle ±π.
    EXPECT_NEAR(angleDiff(mid.heading, a.heading), 0.5 * angleDiff(b.heading, a.heading), 1e-12);
  }
  testing::expectTangentMatchesPositions(PolylinePath({{0, 0}, {1, 0}, {2, 0}}), 10);
}

TEST(PolylinePath, PositionHasUnitSpeedAndHeadingIsContinuous) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::vector<Vec2> pts;
  for (int i = 0; i < 50; ++i) pts.emplace_back(0.1 * i, u(rng));
  const PolylinePath path(pts);
  const auto nearVertex = [&path](double s) {
    for (const PathPoint& v : path.vertices()) {
      if (std::abs(v.s - s) < 2e-5) return true;
    }
    return false;
  };
  double prev = path.at(0.0).heading;
  for (double s = 1e-4; s < path.length() - 1e-4; s += 1e-3) {
    const PathPoint q = path.at(s);
    const Vec2 fwd = (path.at(s + 1e-5).position - path.at(s - 1e-5).position) / 2e-5;
    if (!nearVertex(s)) {  // across a corner the difference cuts the chord
      ASSERT_NEAR(fwd.norm(), 1.0, 1e-9) << s;
    }
    ASSERT_LT(std::abs(angleDiff(q.heading, prev)), 0.05) << s;
    prev = q.heading;
  }
}

TEST(PolylinePath, ProjectionIsExactOnTheSegments) {
  const PolylinePath path({{0, 0}, {2, 0}, {2, 1}});
  const PathProjection a = path.project(Vec2(1.0, 0.4));
  EXPECT_NEAR((a.point.position - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.point.s, 1.0, 1e-12);
  EXPECT_GT(a.signed_distance, 0.0);  // left of the eastward leg
  const PathProjection b = path.project(Vec2(2.5, 0.7));
  EXPECT_NEAR(b.point.s, 2.7, 1e-12);
  EXPECT_LT(b.signed_distance, 0.0);  // right of the northward leg
  const PathProjection c = path.project(Vec2(3.0, 3.0));
  EXPECT_NEAR(c.point.s, 3.0, 1e-12);  // beyond the end: the end point
}

TEST(PolylinePath, HintOnAClosedPolylineWrapsAroundTheSeam) {
  const PolylinePath ring(circlePoints(30, 1.0), true);
  const double len = ring.length();
  // 1 cm outside the last segment (from the last waypoint back to the first).
  const Vec2 d = (ring.vertices().front().position - ring.vertices().back().position).normalized();
  const Vec2 p = ring.at(len - 0.05).position + 0.01 * Vec2(d.y(), -d.x());
  EXPECT_NEAR(ring.project(p, 0.1).point.s, len - 0.05, 1e-9);
  EXPECT_NEAR(ring.project(p).point.s, len - 0.05, 1e-9);
}

TEST(PolylinePath, DropsRepeatedPointsAndTheClosingDuplicate) {
  const PolylinePath open({{0, 0}, {0, 0}, {1, 0}, {1, 0}, {2, 0}});
  EXPECT_EQ(open.vertices().size(), 3u);
  EXPECT_NEAR(open.length(), 2.0, 1e-12);
  const PolylinePath closed({{0, 0}, {1, 0}, {1, 1}, {0, 0}}, true);
  EXPECT_EQ(closed.vertices().size(), 3u);
  EXPECT_NEAR(closed.length(), 2.0 + std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(closed.closed());
}

TEST(PolylinePath, RejectsBadWaypointsAndParameters) {
  expectThrowsMentioning([] { PolylinePath({{1, 1}}); }, "at least 2");
  expectThrowsMentioning([] { PolylinePath({{1, 1}, {1, 1}, {1, 1}}); }, "at least 2");
  expectThrowsMentioning([] { PolylinePath({{0, 0}, {1, 0}}, true); }, "at least 3");
  expectThrowsMentioning([] { PolylinePath({{0, 0}, {std::nan(""), 0}}); }, "point 1");
  expectThrowsMentioning([] { PolylinePath({{0, 0}, {INFINITY, 0}}); }, "not finite");
  expectThrowsMentioning([] { PolylinePath({{0, 0}, {1, 0}}, false, {1, 0.5}); }, "window");
  expectThrowsMentioning([] { PolylinePath({{0, 0}, {1, 0}}, false, {10, -0.1}); }, "k_c");
  expectThrowsMentioning([] { PolylinePath({{0, 0}, {1, 0}}, false, {10, std::nan("")}); },
                         "k_c");
  EXPECT_THROW(smoothedTangents({{0, 0}, {0, 0}}, false, 10), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/paths/line_circle.hpp"
#include "path_checks.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
using testing::expectCurvatureMatchesHeadings;
using testing::expectTangentMatchesPositions;

TEST(LinePath, PointsLieOnTheSegmentAtTheirArcLength) {
  const LinePath line(Vec2(1.0, 1.0), Vec2(4.0, 5.0));  // a 3-4-5 triangle
  EXPECT_DOUBLE_EQ(line.length(), 5.0);
  EXPECT_FALSE(line.closed());
  const PathPoint mid = line.at(2.5);
  EXPECT_NEAR((mid.position - Vec2(2.5, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(mid.heading, std::atan2(4.0, 3.0), 1e-12);
  EXPECT_EQ(mid.curvature, 0.0);
  expectTangentMatchesPositions(line, 50);
}

TEST(LinePath, ArcLengthIsClampedToTheSegment) {
  const LinePath line(Vec2(0.0, 0.0), Vec2(2.0, 0.0));
  EXPECT_NEAR((line.at(-1.0).position - Vec2(0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((line.at(7.0).position - Vec2(2.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(line.at(std::nan("")).s, 0.0);
}

TEST(LinePath, SignedDistanceIsPositiveLeftOfTheDirection) {
  const LinePath east(Vec2(0.0, 0.0), Vec2(2.0, 0.0));
  EXPECT_NEAR(east.project(Vec2(0.5, 0.3)).signed_distance, 0.3, 1e-12);
  EXPECT_NEAR(east.project(Vec2(1.5, -0.2)).signed_distance, -0.2, 1e-12);
  EXPECT_NEAR(east.project(Vec2(1.5, -0.2)).point.s, 1.5, 1e-12);
  // The same points seen from the reversed line change side.
  const LinePath west(Vec2(2.0, 0.0), Vec2(0.0, 0.0));
  EXPECT_NEAR(west.project(Vec2(0.5, 0.3)).signed_distance, -0.3, 1e-12);
}

TEST(LinePath, ProjectionBeyondAnEndIsTheEndPoint) {
  const LinePath line(Vec2(0.0, 0.0), Vec2(2.0, 0.0));
  EXPECT_NEAR(line.project(Vec2(3.0, 1.0)).point.s, 2.0, 1e-12);
  EXPECT_NEAR(line.project(Vec2(-3.0, -1.0)).point.s, 0.0, 1e-12);
}

TEST(LinePath, RejectsDegenerateOrNonFiniteEnds) {
  EXPECT_THROW(LinePath(Vec2(1.0, 1.0), Vec2(1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(LinePath(Vec2(std::nan(""), 0.0), Vec2(1.0, 1.0)), std::invalid_argument);
  EXPECT_THROW(LinePath(Vec2(0.0, 0.0), Vec2(INFINITY, 1.0)), std::invalid_argument);
}

TEST(CirclePath, CurvatureSignFollowsTheSenseOfRotation) {
  const CirclePath ccw(Vec2(1.0, -1.0), 0.5, true);
  const CirclePath cw(Vec2(1.0, -1.0), 0.5, false);
  EXPECT_NEAR(ccw.length(), kPi, 1e-12);
  EXPECT_TRUE(ccw.closed());
  for (double s : {0.0, 0.7, 2.0, 3.1}) {
    EXPECT_NEAR(ccw.at(s).curvature, 2.0, 1e-12);
    EXPECT_NEAR(cw.at(s).curvature, -2.0, 1e-12);
    EXPECT_NEAR((ccw.at(s).position - Vec2(1.0, -1.0)).norm(), 0.5, 1e-12);
  }
  // Starting at angle 0 (east of the centre): counter-clockwise heads north, clockwise south.
  EXPECT_NEAR(ccw.at(0.0).heading, kPi / 2, 1e-12);
  EXPECT_NEAR(cw.at(0.0).heading, -kPi / 2, 1e-12);
  for (const CirclePath* c : {&ccw, &cw}) {
    expectTangentMatchesPositions(*c, 200);
    expectCurvatureMatchesHeadings(*c, 200, 1e-6);
  }
}

TEST(CirclePath, StartAngleAndWrapping) {
  const CirclePath c(Vec2::Zero(), 2.0, true, kPi / 2);
  EXPECT_NEAR((c.at(0.0).position - Vec2(0.0, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.at(c.length() + 0.3).position - c.at(0.3).position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.at(-0.3).position - c.at(c.length() - 0.3).position).norm(), 0.0, 1e-12);
}

TEST(CirclePath, ProjectionIsRadialWithInsideLeftOfACounterClockwiseCircle) {
  const Vec2 centre(0.5, 0.2);
  const CirclePath ccw(centre, 1.5, true, 0.3);
  const CirclePath cw(centre, 1.5, false, 0.3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int i = 0; i < 500; ++i) {
    const Vec2 p = centre + Vec2(u(rng), u(rng));
    const double r = (p - centre).norm();
    const Vec2 expected = centre + 1.5 * (p - centre) / r;
    const PathProjection a = ccw.project(p), b = cw.project(p);
    ASSERT_NEAR((a.point.position - expected).norm(), 0.0, 1e-9);
    ASSERT_NEAR((b.point.position - expected).norm(), 0.0, 1e-9);
    ASSERT_NEAR(a.signed_distance, 1.5 - r, 1e-9);  // inside is left of ccw
    ASSERT_NEAR(b.signed_distance, r - 1.5, 1e-9);  // and right of cw
  }
}

TEST(CirclePath, CentreProjectsToAFinitePointOneRadiusAway) {
  const CirclePath c(Vec2(1.0, 2.0), 0.8);
  for (auto hint : {std::optional<double>{}, std::optional<double>{1.0}}) {
    const PathProjection p = c.project(Vec2(1.0, 2.0), hint);
    EXPECT_TRUE(p.point.position.allFinite());
    EXPECT_TRUE(std::isfinite(p.point.heading));
    EXPECT_NEAR(p.signed_distance, 0.8, 1e-12);
  }
  // With a hint the centre keeps the hinted point, so the projection does not jump.
  EXPECT_NEAR(c.project(Vec2(1.0, 2.0), 1.0).point.s, 1.0, 1e-12);
}

TEST(CirclePath, RejectsBadParameters) {
  EXPECT_THROW(CirclePath(Vec2::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(CirclePath(Vec2::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(CirclePath(Vec2::Zero(), INFINITY), std::invalid_argument);
  EXPECT_THROW(CirclePath(Vec2(std::nan(""), 0.0), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

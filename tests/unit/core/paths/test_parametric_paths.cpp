#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/paths/eight_path.hpp"
#include "core/paths/sinusoid_path.hpp"
#include "path_checks.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
using testing::chordLength;
using testing::expectCurvatureMatchesHeadings;
using testing::expectTangentMatchesPositions;

// The thesis' curves written out here, independently of the library, to measure arc length by
// summing many small chords in the curve parameter p.
Vec2 eightPoint(double a, double b, double p) { return {a * std::sin(2 * p), b * std::sin(p)}; }
Vec2 sinusoidPoint(double p) { return {p, std::sin(1.5 * p)}; }

template <typename F>
double chordSum(F curve, double p0, double p1, int n) {
  double sum = 0.0;
  Vec2 prev = curve(p0);
  for (int i = 1; i <= n; ++i) {
    const Vec2 next = curve(p0 + (p1 - p0) * i / n);
    sum += (next - prev).norm();
    prev = next;
  }
  return sum;
}

TEST(EightPath, StartsAtTheOriginHeadingAlongTheInitialTangent) {
  const EightPath eight = EightPath::pathFollowing();
  const PathPoint start = eight.at(0.0);
  EXPECT_NEAR(start.position.norm(), 0.0, 1e-12);
  // dx/dp = 3.6, dy/dp = 1.2 at p = 0.
  EXPECT_NEAR(start.heading, std::atan2(1.2, 3.6), 1e-9);
  // The curve is point-symmetric about the origin (r(−p) = −r(p)): an inflection point.
  EXPECT_NEAR(start.curvature, 0.0, 1e-9);
  EXPECT_TRUE(eight.closed());
}

TEST(EightPath, CrossesItselfAtTheOriginHalfwayRound) {
  const EightPath eight = EightPath::pathFollowing();
  // x(p + π) = x(p), y(p + π) = −y(p) and the speed is π-periodic, so p = π is s = L/2.
  const PathPoint half = eight.at(eight.length() / 2);
  EXPECT_NEAR(half.position.norm(), 0.0, 1e-9);
  EXPECT_NEAR(half.heading, std::atan2(-1.2, 3.6), 1e-9);
  // Two branches through one point at an angle of 2·atan(1/3).
  EXPECT_NEAR(angleDiff(eight.at(0.0).heading, half.heading), 2 * std::atan(1.0 / 3.0), 1e-9);
}

TEST(EightPath, LobeTopsAndTipsHaveTheirGeometricCurvature) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  // Top of the upper lobe (p = π/2, a quarter round by symmetry): moving in −x along the graph
  // y ≈ 1.2 − (0.6/3.6²)·x², concave: turning left with κ = 1.2/3.6² .
  const PathPoint top = eight.at(len / 4);
  EXPECT_NEAR((top.position - Vec2(0.0, 1.2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(angleDiff(top.heading, kPi)), 0.0, 1e-9);
  EXPECT_NEAR(top.curvature, 1.2 / (3.6 * 3.6), 1e-9);
  // The lower lobe runs clockwise: the same point mirrored turns right.
  const PathPoint bottom = eight.at(3 * len / 4);
  EXPECT_NEAR((bottom.position - Vec2(0.0, -1.2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(bottom.curvature, -1.2 / (3.6 * 3.6), 1e-9);
  // Right tip (p = π/4): x = 1.8 − 3.6u², y = y0 + (1.2/√2)u near it, so x(y) has second
  // derivative −7.2/(1.2²/2) = −10: moving in +y and bending towards −x, κ = +10.
  const PathPoint tip = eight.at(eight.arcLengthAt(kPi / 4));
  EXPECT_NEAR((tip.position - Vec2(1.8, 1.2 / std::sqrt(2.0))).norm(), 0.0, 1e-9);
  EXPECT_NEAR(tip.heading, kPi / 2, 1e-9);
  EXPECT_NEAR(tip.curvature, 10.0, 1e-6);
}

TEST(EightPath, LengthIsPlausibleAndMatchesDenseChords) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  // x varies by 14.4 over one round and y by 4.8: Minkowski gives √(14.4² + 4.8²) ≤ L, and
  // |r'| ≤ |x'| + |y'| gives L ≤ 19.2.
  EXPECT_GT(len, std::hypot(14.4, 4.8));
  EXPECT_LT(len, 19.2);
  EXPECT_NEAR(len, chordSum([](double p) { return eightPoint(1.8, 1.2, p); }, 0, 2 * kPi,
                            1000000), 1e-8);
  // |dP/ds| = 1 overall: chords between at() samples add up to the table's length.
  EXPECT_NEAR(chordLength(eight, 100000), len, 1e-6);
}

TEST(EightPath, ArcLengthMapsToTheRightCurvePoint) {
  const EightPath eight = EightPath::pathFollowing();
  for (double s : {0.37, 1.9, 4.2, 7.0, 9.81, 15.1}) {
    const double p = eight.parameterAt(s);
    // The chord sum from p = 0 to the reported p is the requested arc length ...
    EXPECT_NEAR(chordSum([](double q) { return eightPoint(1.8, 1.2, q); }, 0, p, 200000), s,
                1e-8);
    // ... and at(s) is the curve point of that p.
    EXPECT_NEAR((eight.at(s).position - eightPoint(1.8, 1.2, p)).norm(), 0.0, 1e-12);
  }
}

TEST(EightPath, TangentAndCurvatureMatchFiniteDifferences) {
  for (const EightPath& eight : {EightPath::pathFollowing(), EightPath::dribbling()}) {
    expectTangentMatchesPositions(eight, 4000);
    expectCurvatureMatchesHeadings(eight, 4000, 1e-4);
  }
}

TEST(EightPath, WrapsAroundAsAClosedPath) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  for (double s : {0.1, 3.0, 8.5}) {
    EXPECT_NEAR((eight.at(s + len).position - eight.at(s).position).norm(), 0.0, 1e-9);
    EXPECT_NEAR((eight.at(s - 2 * len).position - eight.at(s).position).norm(), 0.0, 1e-9);
  }
  // Just below the end is just before the start: the curve is closed and smooth there.
  EXPECT_NEAR((eight.at(len - 1e-7).position - eight.at(0.0).position).norm(), 0.0, 1e-6);
  EXPECT_NEAR(angleDiff(eight.at(len - 1e-7).heading, eight.at(0.0).heading), 0.0, 1e-6);
}

TEST(EightPath, DribblingVariantHasTheSmallerLobes) {
  const EightPath small = EightPath::dribbling();
  EXPECT_DOUBLE_EQ(small.xAmplitude(), 1.8);
  EXPECT_DOUBLE_EQ(small.yAmplitude(), 1.0);
  EXPECT_NEAR(small.at(0.0).heading, std::atan2(1.0, 3.6), 1e-9);
  EXPECT_NEAR((small.at(small.length() / 4).position - Vec2(0.0, 1.0)).norm(), 0.0, 1e-9);
  // The speed √(x'² + b²cos²p) grows with b, so the flatter eight is shorter.
  EXPECT_LT(small.length(), EightPath::pathFollowing().length());
  EXPECT_NEAR(small.length(),
              chordSum([](double p) { return eightPoint(1.8, 1.0, p); }, 0, 2 * kPi, 1000000),
              1e-8);
  // Tip radius b²/(8a) = 1/14.4.
  EXPECT_NEAR(small.at(small.arcLengthAt(kPi / 4)).curvature, 14.4, 1e-6);
}

TEST(EightPath, RejectsNonPositiveAmplitudes) {
  EXPECT_THROW(EightPath(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(EightPath(1.8, -1.0), std::invalid_argument);
  EXPECT_THROW(EightPath(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(EightPath(1.8, INFINITY), std::invalid_argument);
}

TEST(SinusoidPath, DefaultIsOnePeriodCentredOnTheOrigin) {
  const SinusoidPath sine;
  EXPECT_FALSE(sine.closed());
  const PathPoint start = sine.at(0.0), end = sine.at(sine.length());
  EXPECT_NEAR((start.position - Vec2(-2 * kPi / 3, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((end.position - Vec2(2 * kPi / 3, 0.0)).norm(), 0.0, 1e-9);
  // dy/dx = 1.5 cos(1.5x) = −1.5 at both ends.
  EXPECT_NEAR(start.heading, std::atan(-1.5), 1e-9);
  EXPECT_NEAR(end.heading, std::atan(-1.5), 1e-9);
  // Open: clamped beyond the ends.
  EXPECT_NEAR((sine.at(-3.0).position - start.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((sine.at(sine.length() + 3.0).position - end.position).norm(), 0.0, 1e-12);
}

TEST(SinusoidPath, CrestAndTroughHaveTheGraphCurvature) {
  const SinusoidPath sine;
  // For a graph y(x) with y' = 0 the curvature is y'' = −2.25 sin(1.5x): −2.25 at the crest.
  const PathPoint crest = sine.at(sine.arcLengthAt(kPi / 3));
  EXPECT_NEAR((crest.position - Vec2(kPi / 3, 1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(crest.heading, 0.0, 1e-9);
  EXPECT_NEAR(crest.curvature, -2.25, 1e-9);
  const PathPoint trough = sine.at(sine.arcLengthAt(-kPi / 3));
  EXPECT_NEAR((trough.position - Vec2(-kPi / 3, -1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(trough.curvature, 2.25, 1e-9);
  // Odd symmetry: the middle of the arc length is the origin, an inflection point.
  const PathPoint mid = sine.at(sine.length() / 2);
  EXPECT_NEAR(mid.position.norm(), 0.0, 1e-9);
  EXPECT_NEAR(mid.curvature, 0.0, 1e-9);
}

TEST(SinusoidPath, LengthMatchesDenseChordsAndTheBounds) {
  const SinusoidPath sine;
  const double w = 4 * kPi / 3;
  EXPECT_GT(sine.length(), std::hypot(w, 4.0));
  EXPECT_LT(sine.length(), w + 4.0);
  EXPECT_NEAR(sine.length(), chordSum(sinusoidPoint, -w / 2, w / 2, 1000000), 1e-8);
  EXPECT_NEAR(chordLength(sine, 100000), sine.length(), 1e-6);
  const SinusoidPath part(0.5, 3.0);
  EXPECT_NEAR(part.length(), chordSum(sinusoidPoint, 0.5, 3.0, 1000000), 1e-8);
  EXPECT_NEAR(part.at(0.0).position.x(), 0.5, 1e-12);
}

TEST(SinusoidPath, TangentAndCurvatureMatchFiniteDifferences) {
  const SinusoidPath sine;
  expectTangentMatchesPositions(sine, 2000);
  expectCurvatureMatchesHeadings(sine, 2000, 1e-5);
}

TEST(SinusoidPath, RejectsBadRanges) {
  EXPECT_THROW(SinusoidPath(1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SinusoidPath(2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(SinusoidPath(0.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(SinusoidPath(0.0, 1000.0), std::invalid_argument);
}

TEST(ParametricPath, GeneralCurveGetsTheSameMachinery) {
  // An ellipse x = 2cos p, y = sin p, closed: curvature at (2, 0) is a/b² = 2, at (0, 1) b/a² .
  const ParametricPath ellipse(
      [](double p) {
        return CurveSample{Vec2(2 * std::cos(p), std::sin(p)), Vec2(-2 * std::sin(p), std::cos(p)),
                           Vec2(-2 * std::cos(p), -std::sin(p))};
      },
      0.0, 2 * kPi, true);
  EXPECT_NEAR(ellipse.at(0.0).curvature, 2.0, 1e-9);
  EXPECT_NEAR(ellipse.at(ellipse.length() / 4).curvature, 0.25, 1e-9);
  // Ramanujan's approximation of the perimeter, accurate to ~1e-5 relative for b/a = 1/2.
  const double h = 1.0 / 9.0;
  EXPECT_NEAR(ellipse.length(), kPi * 3 * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h))), 1e-6);
  expectTangentMatchesPositions(ellipse, 500);
  expectCurvatureMatchesHeadings(ellipse, 500, 1e-5);
}

TEST(ParametricPath, RejectsCurvesThatAreNotRegularOrDoNotClose) {
  const auto arc = [](double p) {
    return CurveSample{Vec2(std::cos(p), std::sin(p)), Vec2(-std::sin(p), std::cos(p)),
                       Vec2(-std::cos(p), -std::sin(p))};
  };
  EXPECT_THROW(ParametricPath(arc, 0.0, kPi, true), std::invalid_argument);  // half circle
  EXPECT_NO_THROW(ParametricPath(arc, 0.0, kPi, false));
  EXPECT_THROW(ParametricPath(arc, 0.0, kPi, false, 4), std::invalid_argument);
  const auto cusp = [](double p) {  // (p³, p²) stops at p = 0
    return CurveSample{Vec2(p * p * p, p * p), Vec2(3 * p * p, 2 * p), Vec2(6 * p, 2.0)};
  };
  EXPECT_THROW(ParametricPath(cusp, -1.0, 1.0, false, 64), std::invalid_argument);
  EXPECT_THROW(ParametricPath(ParametricPath::Curve{}, 0.0, 1.0, false), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

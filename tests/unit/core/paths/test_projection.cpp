#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"
#include "core/paths/parametric_path.hpp"
#include "core/paths/polyline_path.hpp"
#include "core/paths/sinusoid_path.hpp"
#include "path_checks.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
using testing::bruteForceDistance;

struct NamedPath {
  std::string name;
  std::shared_ptr<const Path> path;
  bool smooth;  // heading is the geometric tangent (not a smoothed polyline)
};

std::vector<NamedPath> allPaths() {
  std::vector<Vec2> zigzag;
  for (int i = 0; i < 30; ++i) zigzag.emplace_back(0.1 * i, (i / 5) % 2 == 0 ? 0.02 * (i % 5) : 0.1 - 0.02 * (i % 5));
  std::vector<Vec2> ring;
  for (int i = 0; i < 40; ++i) ring.push_back(1.2 * unitVector(2 * kPi * i / 40));
  return {
      {"eight", std::make_shared<EightPath>(EightPath::pathFollowing()), true},
      {"eight-dribbling", std::make_shared<EightPath>(EightPath::dribbling()), true},
      {"sinusoid", std::make_shared<SinusoidPath>(), true},
      {"circle-ccw", std::make_shared<CirclePath>(Vec2(0.3, 0.1), 1.0, true), true},
      {"circle-cw", std::make_shared<CirclePath>(Vec2(0.3, 0.1), 1.0, false), true},
      {"line", std::make_shared<LinePath>(Vec2(-2.0, 0.5), Vec2(2.0, -0.5)), true},
      {"polyline-zigzag", std::make_shared<PolylinePath>(zigzag), false},
      {"polyline-ring", std::make_shared<PolylinePath>(ring, true), false},
  };
}

// Random points near the path: a path point moved by up to 0.6 m in a random direction.
std::vector<Vec2> pointsNear(const Path& path, std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> s(0.0, path.length());
  std::uniform_real_distribution<double> r(0.0, 0.6);
  std::uniform_real_distribution<double> a(-kPi, kPi);
  std::vector<Vec2> out;
  for (int i = 0; i < n; ++i) out.push_back(path.at(s(rng)).position + r(rng) * unitVector(a(rng)));
  return out;
}

TEST(Projection, IsTheTrueClosestPointOfEveryPath) {
  std::mt19937 rng(2024);
  for (const auto& [name, path, smooth] : allPaths()) {
    for (const Vec2& p : pointsNear(*path, rng, 150)) {
      const PathProjection proj = path->project(p);
      const double d = (p - proj.point.position).norm();
      const double brute = bruteForceDistance(*path, p);
      // Never worse than dense sampling, and dense sampling is never better than the truth.
      ASSERT_LE(d, brute + 1e-9) << name << " p = " << p.transpose();
      ASSERT_GE(d, brute - 2e-6) << name << " p = " << p.transpose();
      ASSERT_TRUE(std::isfinite(proj.signed_distance));
    }
  }
}

TEST(Projection, NearTieBetweenTwoBranchesPicksTheCloserOne) {
  // A thin ellipse (a = 1, b = 0.1): points just off its major axis are almost equally close
  // to the upper and the lower half. Whichever half a coarse sample happens to land nearer to,
  // the truly closer one (the side the point is pushed to) must win. A random start parameter
  // varies where the coarse samples fall.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> start(0.0, 2 * kPi), x(-0.5, 0.5), mag(2e-5, 1e-4);
  for (int i = 0; i < 60; ++i) {
    const double p0 = start(rng);
    const ParametricPath ellipse(
        [](double p) {
          return CurveSample{Vec2(std::cos(p), 0.1 * std::sin(p)),
                             Vec2(-std::sin(p), 0.1 * std::cos(p)),
                             Vec2(-std::cos(p), -0.1 * std::sin(p))};
        },
        p0, p0 + 2 * kPi, true, 1024);
    const double side = (i % 2 == 0 ? 1.0 : -1.0);
    const Vec2 p(x(rng), side * mag(rng));
    const PathProjection proj = ellipse.project(p);
    ASSERT_GT(side * proj.point.position.y(), 0.0) << "p0 = " << p0 << " p = " << p.transpose();
    ASSERT_NEAR((p - proj.point.position).norm(), bruteForceDistance(ellipse, p), 1e-8);
  }
}

TEST(Projection, ResidualIsOrthogonalToTheTangentAndSignedDistanceIsItsLength) {
  std::mt19937 rng(77);
  for (const auto& [name, path, smooth] : allPaths()) {
    if (!smooth) continue;
    for (const Vec2& p : pointsNear(*path, rng, 150)) {
      const PathProjection proj = path->project(p);
      const bool at_end = !path->closed() &&
                          (proj.point.s < 1e-9 || proj.point.s > path->length() - 1e-9);
      if (at_end) continue;
      const Vec2 residual = p - proj.point.position;
      ASSERT_NEAR(residual.dot(unitVector(proj.point.heading)), 0.0, 1e-7) << name;
      ASSERT_NEAR(std::abs(proj.signed_distance), residual.norm(), 1e-7) << name;
    }
  }
}

TEST(Projection, PointOffsetAlongTheNormalComesBackWithThatSignedOffset) {
  std::mt19937 rng(5);
  for (const auto& [name, path, smooth] : allPaths()) {
    if (!smooth) continue;
    std::uniform_real_distribution<double> s(0.0, path->length());
    std::uniform_real_distribution<double> offset(-0.05, 0.05);
    for (int i = 0; i < 200; ++i) {
      const PathPoint q = path->at(s(rng));
      // Keep inside the radius of curvature, where Q stays the closest point locally.
      const double delta = offset(rng) * std::min(1.0, 0.5 / (1e-9 + std::abs(q.curvature)) / 0.05);
      const Vec2 p = q.position + delta * unitVector(q.heading + kPi / 2);
      const PathProjection proj = path->project(p, q.s);
      ASSERT_NEAR(proj.signed_distance, delta, 1e-7) << name << " s = " << q.s;
      ASSERT_NEAR(angleDiff(proj.point.s / path->length() * 2 * kPi,
                            q.s / path->length() * 2 * kPi), 0.0, 1e-6) << name;
    }
  }
}

TEST(Projection, SignedDistanceSideOnTheEight) {
  const EightPath eight = EightPath::pathFollowing();
  // The upper lobe runs counter-clockwise: its inside is left (positive) ...
  EXPECT_GT(eight.project(Vec2(0.9, 0.6)).signed_distance, 0.0);
  EXPECT_GT(eight.project(Vec2(-0.9, 0.6)).signed_distance, 0.0);
  // ... the lower lobe clockwise: its inside is right (negative).
  EXPECT_LT(eight.project(Vec2(0.9, -0.6)).signed_distance, 0.0);
  EXPECT_LT(eight.project(Vec2(-0.9, -0.6)).signed_distance, 0.0);
  // Above the upper lobe is outside a counter-clockwise loop: right.
  EXPECT_NEAR(eight.project(Vec2(0.0, 2.0)).signed_distance, -0.8, 1e-9);
  EXPECT_NEAR(eight.project(Vec2(0.0, -2.0)).signed_distance, 0.8, 1e-9);
}

TEST(Projection, SignedDistanceSideOnTheSinusoid) {
  const SinusoidPath sine;  // runs in +x
  EXPECT_NEAR(sine.project(Vec2(kPi / 3, 1.5)).signed_distance, 0.5, 1e-9);
  EXPECT_NEAR(sine.project(Vec2(-kPi / 3, -1.3)).signed_distance, -0.3, 1e-9);
}

TEST(Projection, HintKeepsTheCurrentBranchAtTheEightsCrossing) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  const auto onBranchNear = [len](double s, double target) {
    return std::abs(std::remainder(s - target, len)) < 0.3;
  };
  // At the crossing point itself both branches are at distance 0: the hint decides.
  EXPECT_TRUE(onBranchNear(eight.project(Vec2::Zero(), 0.0).point.s, 0.0));
  EXPECT_TRUE(onBranchNear(eight.project(Vec2::Zero(), len / 2).point.s, len / 2));
  EXPECT_TRUE(onBranchNear(eight.project(Vec2::Zero(), 0.02).point.s, 0.0));
  EXPECT_TRUE(onBranchNear(eight.project(Vec2::Zero(), len / 2 - 0.02).point.s, len / 2));

  // Just past the crossing on the second branch, a point pushed towards the first branch is
  // closer to the first branch; without a hint the projection jumps there, with the hint it
  // stays where the robot is.
  const PathPoint q = eight.at(len / 2 + 0.1);
  const Vec2 towards_first = unitVector(q.heading + kPi / 2);  // left of the down-going branch
  const Vec2 p = q.position + 0.05 * towards_first;
  const PathProjection free = eight.project(p);
  const PathProjection hinted = eight.project(p, q.s - 0.02);
  ASSERT_TRUE(onBranchNear(free.point.s, 0.0)) << free.point.s;
  EXPECT_LT((p - free.point.position).norm(), (p - hinted.point.position).norm());
  EXPECT_TRUE(onBranchNear(hinted.point.s, q.s)) << hinted.point.s;
  EXPECT_NEAR(hinted.signed_distance, 0.05, 1e-7);
}

TEST(Projection, FollowingThroughTheCrossingWithHintsNeverSwitchesBranch) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  // Up to the 0.26 m distance error of the ch. 4.4 experiments, on either side.
  for (double side : {-0.26, -0.1, -0.04, 0.04, 0.1, 0.26}) {
    double hint = len / 2 - 0.6;
    for (double s = len / 2 - 0.5; s < len / 2 + 0.5; s += 0.02) {
      const PathPoint q = eight.at(s);
      const Vec2 p = q.position + side * unitVector(q.heading + kPi / 2);
      const PathProjection proj = eight.project(p, hint);
      ASSERT_NEAR(proj.point.s, s, 1e-3) << "side " << side << " s " << s;
      hint = proj.point.s;
    }
  }
}

TEST(Projection, HintedBranchIsKeptWhileItHasAClosestPointNearTheHint) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  // Below the lower lobe, hinted at the top of the upper lobe: the flat top (radius 10.8 m)
  // is that branch's own closest point to the query, so the hinted projection stays there,
  // while without a hint the bottom of the lower lobe is found.
  const Vec2 p(0.0, -1.3);
  EXPECT_NEAR(eight.project(p, len / 4).point.s, len / 4, 1e-6);
  EXPECT_NEAR(eight.project(p, len / 4).signed_distance, 2.5, 1e-9);  // left of the top
  EXPECT_NEAR(eight.project(p).point.s, 3 * len / 4, 1e-6);
  EXPECT_NEAR(eight.project(p).signed_distance, 0.1, 1e-9);  // outside the clockwise lobe
}

TEST(Projection, StaleHintGivesWayToTheGlobalClosestPoint) {
  const EightPath eight = EightPath::pathFollowing();
  // The robot is 1.2 m of arc length ahead of the hint, beyond the ±0.5 m window: the local
  // minimum is the window's edge, and the global search takes over.
  const PathPoint q = eight.at(eight.length() / 4 + 1.2);
  const Vec2 p = q.position + 0.1 * unitVector(q.heading + kPi / 2);
  const PathProjection proj = eight.project(p, eight.length() / 4);
  EXPECT_NEAR(proj.point.s, q.s, 1e-6);
  EXPECT_NEAR(proj.signed_distance, 0.1, 1e-7);
  // On an open path the window stops at the path's end, which is no edge.
  const SinusoidPath sine;
  const Vec2 beyond = sine.at(0.0).position - Vec2(0.3, 0.0);
  EXPECT_NEAR(sine.project(beyond, 0.1).point.s, 0.0, 1e-9);
}

TEST(Projection, FarAndDegenerateQueriesStayFinite) {
  const std::vector<Vec2> far = {{100.0, 0.0}, {-70.0, 70.0}, {0.0, -100.0}, {1e6, 1e6}};
  for (const auto& [name, path, smooth] : allPaths()) {
    for (const Vec2& p : far) {
      for (auto hint : {std::optional<double>{}, std::optional<double>{0.5}}) {
        const PathProjection proj = path->project(p, hint);
        ASSERT_TRUE(proj.point.position.allFinite()) << name;
        ASSERT_TRUE(std::isfinite(proj.point.heading) && std::isfinite(proj.point.curvature));
        ASSERT_TRUE(std::isfinite(proj.signed_distance)) << name;
        ASSERT_LE(std::abs(proj.signed_distance), (p - proj.point.position).norm() + 1e-6);
      }
    }
    // Far points still find the closest point.
    const Vec2 p(100.0, 3.0);
    EXPECT_NEAR((p - path->project(p).point.position).norm(), bruteForceDistance(*path, p), 1e-6)
        << name;
    // Non-finite queries and hints give a finite answer.
    for (auto hint : {std::optional<double>{}, std::optional<double>{std::nan("")}}) {
      const PathProjection bad = path->project(Vec2(std::nan(""), 1.0), hint);
      ASSERT_TRUE(bad.point.position.allFinite() && std::isfinite(bad.signed_distance)) << name;
      const PathProjection bad_hint = path->project(Vec2(0.1, 0.1), std::nan(""));
      ASSERT_TRUE(std::isfinite(bad_hint.signed_distance)) << name;
    }
  }
}

TEST(Projection, HintNearTheSeamOfAClosedPathWraps) {
  const EightPath eight = EightPath::pathFollowing();
  const double len = eight.length();
  // A point just before the start, hinted from just after it (and the other way round).
  const PathPoint q = eight.at(len - 0.1);
  const Vec2 p = q.position + 0.02 * unitVector(q.heading + kPi / 2);
  EXPECT_NEAR(eight.project(p, 0.05).point.s, len - 0.1, 1e-6);
  EXPECT_NEAR(eight.project(eight.at(0.1).position, len - 0.05).point.s, 0.1, 1e-6);
}

}  // namespace
}  // namespace omni::core

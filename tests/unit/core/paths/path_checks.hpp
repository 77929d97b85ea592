#pragma once
// Checks shared by the path tests: finite-difference tangent and curvature, brute-force
// closest point. They use only at() and plain geometry, never a path's own formulas.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/paths/path.hpp"

namespace omni::core::testing {

/// Central difference of the position at s: must be the unit tangent along θ_P.
inline Vec2 positionDerivative(const Path& path, double s, double h) {
  return (path.at(s + h).position - path.at(s - h).position) / (2.0 * h);
}

/// Samples s on a grid and checks |dP/ds| = 1 and ∠(dP/ds) = θ_P. The allowed error grows
/// with κ²h², the truncation error of the central difference.
inline void expectTangentMatchesPositions(const Path& path, int samples, double h = 1e-4) {
  const double margin = path.closed() ? 0.0 : 2.0 * h;
  for (int i = 0; i <= samples; ++i) {
    const double s = margin + (path.length() - 2.0 * margin) * i / samples;
    const PathPoint pt = path.at(s);
    const Vec2 d = positionDerivative(path, s, h);
    const double tol = 1e-7 + pt.curvature * pt.curvature * h * h;
    ASSERT_NEAR(d.norm(), 1.0, tol) << "s = " << s;
    ASSERT_NEAR(angleDiff(std::atan2(d.y(), d.x()), pt.heading), 0.0, tol) << "s = " << s;
  }
}

/// Samples s on a grid and checks c = dθ_P/ds by central differences.
inline void expectCurvatureMatchesHeadings(const Path& path, int samples, double rel_tol,
                                           double h = 1e-4) {
  const double margin = path.closed() ? 0.0 : 2.0 * h;
  for (int i = 0; i <= samples; ++i) {
    const double s = margin + (path.length() - 2.0 * margin) * i / samples;
    const PathPoint pt = path.at(s);
    const double fd = angleDiff(path.at(s + h).heading, path.at(s - h).heading) / (2.0 * h);
    ASSERT_NEAR(fd, pt.curvature, rel_tol * (1.0 + std::abs(pt.curvature))) << "s = " << s;
  }
}

/// Sum of `n` chords between at() positions over the whole path.
inline double chordLength(const Path& path, int n) {
  double sum = 0.0;
  Vec2 prev = path.at(0.0).position;
  for (int i = 1; i <= n; ++i) {
    const Vec2 next = path.at(path.length() * i / n).position;
    sum += (next - prev).norm();
    prev = next;
  }
  return sum;
}

/// Closest distance from p to the path by dense sampling of at() (`n` samples), then a fine
/// local sampling around the best sample.
inline double bruteForceDistance(const Path& path, const Vec2& p, int n = 20000) {
  const double ds = path.length() / n;
  double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double d = (path.at(i * ds).position - p).norm();
    if (d < best) { best = d; best_s = i * ds; }
  }
  for (int i = -200; i <= 200; ++i) {
    best = std::min(best, (path.at(best_s + i * ds / 100.0).position - p).norm());
  }
  return best;
}

}  // namespace omni::core::testing

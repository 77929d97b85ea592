#include "core/nmpc/local_path.hpp"

#include <algorithm>
#include <cmath>

namespace omni::core {

PathJet pathJet(const Path& path, double s, bool higher_order) {
  const PathPoint p = path.at(s);
  PathJet j;
  j.s = s;
  j.position = p.position;
  j.heading = p.heading;
  j.curvature = p.curvature;
  const auto curvature = [&](double ds) { return path.at(s + ds).curvature; };
  j.dc = (curvature(kJetStep1) - curvature(-kJetStep1)) / (2.0 * kJetStep1);
  if (higher_order) {
    const double h2 = kJetStep2;
    j.d2c = (curvature(h2) - 2.0 * p.curvature + curvature(-h2)) / (h2 * h2);
  }
  return j;
}

double projectNear(const Path& path, const Vec2& p, double guess) {
  constexpr double kMaxStep = 0.2;
  constexpr double kWindow = 0.5;
  double s = guess;
  for (int it = 0; it < 8; ++it) {
    const PathPoint q = path.at(s);
    const Vec2 d = p - q.position;
    const Vec2 t = unitVector(q.heading);
    const Vec2 n(-t.y(), t.x());
    const double g = d.dot(t);
    if (std::abs(g) < 1e-10) return s;
    const double denominator = 1.0 - q.curvature * d.dot(n);
    if (denominator < 0.1) break;  // near the centre of curvature: Newton is unreliable
    const double step = std::clamp(g / denominator, -kMaxStep, kMaxStep);
    s += step;
    if (std::abs(s - guess) > kWindow) break;
  }
  return path.project(p, path.normalize(guess)).point.s;
}

}  // namespace omni::core

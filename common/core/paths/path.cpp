#include "core/paths/path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace omni::core {
namespace {

constexpr double kSampleSpacing = 0.02;  // [m] coarse search step: finer than any path feature
constexpr double kHintWindow = 0.5;      // [m] local search half-width around the hint
constexpr double kSwitchMargin = 0.05;   // [m] how much closer another branch must be to win

double squaredDistance(const Path& path, const Vec2& p, double s) {
  return (path.at(s).position - p).squaredNorm();
}

// Golden-section search for the minimum of the squared distance on [lo, hi]; the coarse
// sampling has put one local minimum inside, where the function is unimodal.
double refine(const Path& path, const Vec2& p, double lo, double hi) {
  constexpr double kInvPhi = 0.6180339887498949;
  double a = lo, b = hi;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = squaredDistance(path, p, c), fd = squaredDistance(path, p, d);
  for (int i = 0; i < 48 && (b - a) > 1e-9; ++i) {
    if (fc < fd) {
      b = d; d = c; fd = fc;
      c = b - kInvPhi * (b - a); fc = squaredDistance(path, p, c);
    } else {
      a = c; c = d; fc = fd;
      d = a + kInvPhi * (b - a); fd = squaredDistance(path, p, d);
    }
  }
  return 0.5 * (a + b);
}

// Closest arc length over [lo, hi] by coarse sampling then refinement.
double searchInterval(const Path& path, const Vec2& p, double lo, double hi) {
  const int n = std::max(8, static_cast<int>(std::ceil((hi - lo) / kSampleSpacing)));
  const double step = (hi - lo) / n;
  double best_s = lo, best_d = squaredDistance(path, p, lo);
  for (int i = 1; i <= n; ++i) {
    const double s = lo + i * step;
    const double d = squaredDistance(path, p, s);
    if (d < best_d) { best_d = d; best_s = s; }
  }
  double a = best_s - step, b = best_s + step;
  if (!path.closed()) { a = std::max(a, 0.0); b = std::min(b, path.length()); }
  return refine(path, p, a, b);
}

}  // namespace

double Path::normalize(double s) const {
  const double len = length();
  if (!std::isfinite(s)) return 0.0;
  if (closed()) {
    double w = std::fmod(s, len);
    if (w < 0.0) w += len;
    return w;
  }
  return std::clamp(s, 0.0, len);
}

PathProjection Path::project(const Vec2& p, std::optional<double> hint) const {
  if (!p.allFinite()) return projectionAt(Vec2::Zero(), hint.value_or(0.0));
  const double global = normalize(searchInterval(*this, p, 0.0, length()));
  if (!hint || !std::isfinite(*hint)) return projectionAt(p, global);
  double lo = *hint - kHintWindow, hi = *hint + kHintWindow;
  if (!closed()) { lo = std::max(lo, 0.0); hi = std::min(hi, length()); }
  const double local = normalize(searchInterval(*this, p, lo, hi));
  const double d_local = std::sqrt(squaredDistance(*this, p, local));
  const double d_global = std::sqrt(squaredDistance(*this, p, global));
  return projectionAt(p, d_global < d_local - kSwitchMargin ? global : local);
}

PathProjection Path::projectionAt(const Vec2& p, double s) const {
  PathProjection out;
  out.point = at(s);
  const Vec2 normal = unitVector(out.point.heading + std::numbers::pi / 2);
  out.signed_distance = (p - out.point.position).dot(normal);
  return out;
}

}  // namespace omni::core

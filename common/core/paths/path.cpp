#include "core/paths/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace omni::core {
namespace {

constexpr double kSampleSpacing = 0.02;  // [m] coarse search step: finer than any path feature
constexpr double kHintWindow = 0.5;      // [m] local search half-width around the hint
constexpr double kEdgeTolerance = 1e-6;  // [m] a local minimum this close to the window's edge
constexpr int kMaxCandidates = 4;        // sampled local minima refined per search

double distanceAt(const Path& path, const Vec2& p, double s) {
  return (path.at(s).position - p).norm();
}

struct Candidate {
  double s = 0.0;
  double d = std::numeric_limits<double>::infinity();
};

// Golden-section search for the minimum of the distance on [lo, hi]; the coarse sampling has
// put one local minimum inside, where the function is unimodal.
Candidate refine(const Path& path, const Vec2& p, double lo, double hi) {
  constexpr double kInvPhi = 0.6180339887498949;
  double a = lo, b = hi;
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  double fc = distanceAt(path, p, c), fd = distanceAt(path, p, d);
  for (int i = 0; i < 64 && (b - a) > 1e-10; ++i) {
    if (fc < fd) {
      b = d; d = c; fd = fc;
      c = b - kInvPhi * (b - a); fc = distanceAt(path, p, c);
    } else {
      a = c; c = d; fc = fd;
      d = a + kInvPhi * (b - a); fd = distanceAt(path, p, d);
    }
  }
  const double s = 0.5 * (a + b);
  return {s, distanceAt(path, p, s)};
}

// Keeps the kMaxCandidates smallest distances, sorted ascending.
void offer(std::array<Candidate, kMaxCandidates>& best, const Candidate& c) {
  if (!(c.d < best.back().d)) return;
  best.back() = c;
  for (int i = kMaxCandidates - 1; i > 0 && best[i].d < best[i - 1].d; --i) {
    std::swap(best[i], best[i - 1]);
  }
}

}  // namespace

double Path::normalize(double s) const {
  const double len = length();
  if (!std::isfinite(s)) return 0.0;
  if (closed()) {
    double w = std::fmod(s, len);
    if (w < 0.0) w += len;
    return w < len ? w : 0.0;  // a tiny negative w rounds up to len, which is s = 0 again
  }
  return std::clamp(s, 0.0, len);
}

double Path::closestArcLength(const Vec2& p, double lo, double hi) const {
  if (!(hi > lo)) return lo;
  const int n = std::max(8, static_cast<int>(std::ceil((hi - lo) / kSampleSpacing)));
  const double step = (hi - lo) / n;
  // Every sampled local minimum is a candidate, not only the best sample: where two branches
  // are nearly equally close, the better true minimum may sit beside the slightly worse sample.
  // The distance is 1-Lipschitz in s, so from a sample at d the next (d − d_min − step) metres
  // are all farther than d_min + step and cannot hold a candidate: the scan skips them, which
  // makes it cheap for points near the path. A skipped neighbour counts as +inf.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<Candidate, kMaxCandidates> best{};
  int i = 0;
  double d_left = kInf;
  double d_here = distanceAt(*this, p, lo);
  double d_min = d_here;
  while (i < n) {
    const double slack = d_here - d_min - step;
    const double skip = std::floor(slack / step);  // NaN only when distances overflow
    const int jump = !(skip < n - i) ? n - i : std::max(1, static_cast<int>(skip));
    const double d_next = distanceAt(*this, p, lo + (i + jump) * step);
    if (jump == 1 && d_here <= d_left && d_here <= d_next) offer(best, {lo + i * step, d_here});
    d_left = jump == 1 ? d_here : kInf;
    i += jump;
    d_here = d_next;
    d_min = std::min(d_min, d_here);
  }
  if (d_here <= d_left) offer(best, {hi, d_here});

  // By the same bound, a bracket whose sample exceeds the best sample by more than one step
  // cannot hold the closest point.
  Candidate winner = best.front();
  for (const Candidate& c : best) {
    if (!(c.d - step < best.front().d)) continue;
    const Candidate r =
        refine(*this, p, std::max(lo, c.s - step), std::min(hi, c.s + step));
    if (r.d < winner.d) winner = r;
  }
  return winner.s;
}

PathProjection Path::project(const Vec2& p, std::optional<double> hint) const {
  const bool use_hint = hint.has_value() && std::isfinite(*hint);
  if (!p.allFinite()) {
    // Nothing sensible to measure: report the hinted (or first) point at zero distance.
    PathProjection out;
    out.point = at(use_hint ? *hint : 0.0);
    return out;
  }
  const double len = length();
  if (!use_hint) return projectionAt(p, normalize(closestArcLength(p, 0.0, len)));

  const double h = normalize(*hint);
  double lo = h - kHintWindow, hi = h + kHintWindow;
  bool lo_is_edge = true, hi_is_edge = true;  // false where the window stops at a path end
  if (!closed()) {
    lo_is_edge = lo > 0.0;
    hi_is_edge = hi < len;
    lo = std::max(lo, 0.0);
    hi = std::min(hi, len);
  } else if (hi - lo >= len) {
    lo = 0.0;
    hi = len;
    lo_is_edge = hi_is_edge = false;
  }
  const double raw = closestArcLength(p, lo, hi);
  // A minimum inside the window is the closest point of the hinted branch: keep it, however
  // close another branch is, so the projection never jumps where the path crosses itself. A
  // minimum on the window's edge means that branch has no closest point near the hint any more
  // (the hint is stale): then the global closest point takes over.
  const bool stale = (lo_is_edge && raw - lo < kEdgeTolerance) ||
                     (hi_is_edge && hi - raw < kEdgeTolerance);
  const double local = normalize(raw);
  if (!stale) return projectionAt(p, local);
  const double global = normalize(closestArcLength(p, 0.0, len));
  return projectionAt(p, distanceAt(*this, p, global) < distanceAt(*this, p, local) ? global
                                                                                   : local);
}

PathProjection Path::projectionAt(const Vec2& p, double s) const {
  PathProjection out;
  out.point = at(s);
  const Vec2 normal = unitVector(out.point.heading + std::numbers::pi / 2);
  out.signed_distance = (p - out.point.position).dot(normal);
  return out;
}

}  // namespace omni::core

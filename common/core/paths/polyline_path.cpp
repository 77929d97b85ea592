#include "core/paths/polyline_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace omni::core {
namespace {

void checkWindow(int window) {
  if (window < 2) {
    throw std::invalid_argument("PolylinePath: smoothing window m must be >= 2, got " +
                                std::to_string(window));
  }
}

std::vector<Vec2> cleanedPoints(std::vector<Vec2> points, bool closed) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("PolylinePath: point " + std::to_string(i) +
                                  " is not finite");
    }
  }
  // Zero-length segments have no direction and would stall the arc-length parameter.
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (closed && points.size() > 1 && points.front() == points.back()) points.pop_back();
  const std::size_t needed = closed ? 3 : 2;
  if (points.size() < needed) {
    throw std::invalid_argument(std::string("PolylinePath: an ") +
                                (closed ? "closed" : "open") + " polyline needs at least " +
                                std::to_string(needed) + " distinct points, got " +
                                std::to_string(points.size()));
  }
  return points;
}

}  // namespace

std::vector<double> smoothedTangents(const std::vector<Vec2>& points, bool closed, int window) {
  checkWindow(window);
  const std::size_t n = points.size();
  if (n < 2) throw std::invalid_argument("smoothedTangents: needs at least 2 points");
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    shortest = std::min(shortest, (points[i + 1] - points[i]).norm());
  }
  if (!(shortest > 0.0)) {
    throw std::invalid_argument("smoothedTangents: consecutive points must differ");
  }
  const double degenerate = 1e-9 * shortest;

  std::vector<double> tangent(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t m = std::min<std::size_t>(static_cast<std::size_t>(window),
                                                closed ? n : n - i);
    Vec2 mean = Vec2::Zero();
    for (std::size_t j = 0; j < m; ++j) mean += points[(i + j) % n];
    mean /= static_cast<double>(m);
    Vec2 d = mean - points[i];  // (ch. 7.5.4) θ_P,i = ∠((1/m) Σ P_j − P_i)
    if (d.norm() <= degenerate) {
      d = (closed || i + 1 < n) ? points[(i + 1) % n] - points[i] : points[i] - points[i - 1];
    }
    tangent[i] = std::atan2(d.y(), d.x());
  }
  return tangent;
}

std::vector<double> waypointCurvatures(const std::vector<double>& tangents, bool closed,
                                       double curvature_gain) {
  if (!(curvature_gain >= 0.0) || !std::isfinite(curvature_gain)) {
    throw std::invalid_argument(
        "PolylinePath: curvature gain k_c must be finite and >= 0, got " +
        std::to_string(curvature_gain));
  }
  const std::size_t n = tangents.size();
  std::vector<double> c(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) {
    c[i] = curvature_gain * angleDiff(tangents[i], tangents[i - 1]);  // c_i = k_c(θ_i − θ_i−1)
  }
  if (n > 1) c[0] = closed ? curvature_gain * angleDiff(tangents[0], tangents[n - 1]) : c[1];
  return c;
}

PolylinePath::PolylinePath(std::vector<Vec2> points, bool closed, PolylineSmoothing smoothing)
    : closed_(closed) {
  checkWindow(smoothing.window);
  points = cleanedPoints(std::move(points), closed);
  const std::vector<double> tangent = smoothedTangents(points, closed, smoothing.window);
  const std::vector<double> curvature =
      waypointCurvatures(tangent, closed, smoothing.curvature_gain);

  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  vertices_.resize(n);
  direction_.resize(segments);
  arc_.assign(segments + 1, 0.0);
  for (std::size_t k = 0; k < segments; ++k) {
    const Vec2 d = points[(k + 1) % n] - points[k];
    const double len = d.norm();
    direction_[k] = d / len;
    arc_[k + 1] = arc_[k] + len;
  }
  if (!std::isfinite(arc_.back())) {
    throw std::invalid_argument("PolylinePath: total length overflows");
  }
  for (std::size_t i = 0; i < n; ++i) {
    vertices_[i] = {arc_[i], points[i], tangent[i], curvature[i]};
  }
}

PathPoint PolylinePath::at(double s) const {
  const double sc = normalize(s);
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), sc);
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - arc_.begin() - 1, 0)),
      direction_.size() - 1);
  const PathPoint& a = vertices_[k];
  const PathPoint& b = vertices_[(k + 1) % vertices_.size()];
  const double t = (sc - arc_[k]) / (arc_[k + 1] - arc_[k]);
  return {sc, a.position + (sc - arc_[k]) * direction_[k],
          wrapAngle(a.heading + t * angleDiff(b.heading, a.heading)),
          a.curvature + t * (b.curvature - a.curvature)};
}

void PolylinePath::closestOnSegments(const Vec2& p, double a, double b, double offset,
                                     double& best_s, double& best_d) const {
  const auto first = std::upper_bound(arc_.begin(), arc_.end(), a);
  std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(first - arc_.begin() - 1, 0));
  for (; k < direction_.size() && arc_[k] <= b; ++k) {
    const double lo = std::max(a, arc_[k]), hi = std::min(b, arc_[k + 1]);
    if (lo > hi) continue;
    const Vec2& start = vertices_[k].position;
    const double s = std::clamp(arc_[k] + (p - start).dot(direction_[k]), lo, hi);
    const double d = (start + (s - arc_[k]) * direction_[k] - p).norm();
    if (d < best_d) {
      best_d = d;
      best_s = s + offset;
    }
  }
}

double PolylinePath::closestArcLength(const Vec2& p, double lo, double hi) const {
  const double len = length();
  double best_s = lo, best_d = std::numeric_limits<double>::infinity();
  if (!closed_) {
    closestOnSegments(p, std::max(lo, 0.0), std::min(hi, len), 0.0, best_s, best_d);
    return best_s;
  }
  // A window that reaches past either end of a loop is searched as pieces of laps.
  for (double lap = std::floor(lo / len); lap * len <= hi; lap += 1.0) {
    const double offset = lap * len;
    closestOnSegments(p, std::max(lo - offset, 0.0), std::min(hi - offset, len), offset, best_s,
                      best_d);
  }
  return best_s;
}

}  // namespace omni::core

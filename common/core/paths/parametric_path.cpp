#include "core/paths/parametric_path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace omni::core {
namespace {

// Gauss–Legendre 5-point nodes and weights on [−1, 1]: exact for polynomials of degree 9.
constexpr std::array<double, 5> kGaussNode = {
    -0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeight = {
    0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
    0.2369268850561891};

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

double parametricCurvature(const CurveSample& c) {
  const double speed = c.first.norm();
  return cross(c.first, c.second) / (speed * speed * speed);
}

ParametricPath::ParametricPath(Curve curve, double p_begin, double p_end, bool closed,
                               int intervals)
    : curve_(std::move(curve)), p_begin_(p_begin), p_end_(p_end), closed_(closed) {
  if (!curve_) throw std::invalid_argument("ParametricPath: curve must be callable");
  if (!std::isfinite(p_begin) || !std::isfinite(p_end) || !(p_end > p_begin)) {
    throw std::invalid_argument(
        "ParametricPath: parameter range must be finite with p_end > p_begin");
  }
  if (intervals < 16) {
    throw std::invalid_argument("ParametricPath: intervals must be >= 16, got " +
                                std::to_string(intervals));
  }
  dp_ = (p_end - p_begin) / intervals;
  arc_.resize(static_cast<std::size_t>(intervals) + 1);
  speed_.resize(arc_.size());
  arc_[0] = 0.0;
  for (std::size_t k = 0; k < arc_.size(); ++k) {
    const double p = p_begin_ + static_cast<double>(k) * dp_;
    const CurveSample c = curve_(p);
    speed_[k] = c.first.norm();
    if (!c.position.allFinite() || !c.second.allFinite() || !std::isfinite(speed_[k]) ||
        !(speed_[k] > 0.0)) {
      throw std::invalid_argument("ParametricPath: curve must be finite and regular (r'(p) != 0)"
                                  " over the parameter range; fails at p = " + std::to_string(p));
    }
    if (k > 0) arc_[k] = arc_[k - 1] + integrateSpeed(p - dp_, p);
  }
  if (closed_) {
    const CurveSample a = curve_(p_begin_), b = curve_(p_end_);
    const double scale = 1e-9 * std::max(1.0, length());
    if ((a.position - b.position).norm() > scale ||
        (a.first / a.first.norm() - b.first / b.first.norm()).norm() > 1e-9) {
      throw std::invalid_argument(
          "ParametricPath: a closed curve must end where it starts, with the same tangent");
    }
  }
}

double ParametricPath::integrateSpeed(double a, double b) const {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNode.size(); ++i) {
    sum += kGaussWeight[i] * curve_(mid + half * kGaussNode[i]).first.norm();
  }
  return half * sum;
}

double ParametricPath::parameterAt(double s) const {
  const double sc = normalize(s);
  // Node interval [k, k+1] with arc_[k] <= sc < arc_[k+1] (the last one for sc = length).
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), sc);
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - arc_.begin() - 1, 0)),
      arc_.size() - 2);
  const double h = arc_[k + 1] - arc_[k];
  const double t = (sc - arc_[k]) / h;
  const double t2 = t * t, t3 = t2 * t;
  // Cubic Hermite basis on the unit interval: values p_k, p_{k+1}, slopes h/|r'| at both ends.
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
  const double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
  const double p_k = p_begin_ + static_cast<double>(k) * dp_;
  return h00 * p_k + h10 * h / speed_[k] + h01 * (p_k + dp_) + h11 * h / speed_[k + 1];
}

double ParametricPath::arcLengthAt(double p) const {
  const double span = p_end_ - p_begin_;
  double u = std::isfinite(p) ? p - p_begin_ : 0.0;
  if (closed_) {
    u = std::fmod(u, span);
    if (u < 0.0) u += span;
  } else {
    u = std::clamp(u, 0.0, span);
  }
  const std::size_t k = std::min(static_cast<std::size_t>(u / dp_), arc_.size() - 2);
  const double p_k = p_begin_ + static_cast<double>(k) * dp_;
  return normalize(arc_[k] + integrateSpeed(p_k, p_begin_ + u));
}

PathPoint ParametricPath::at(double s) const {
  const double sc = normalize(s);
  const CurveSample c = curve_(parameterAt(sc));
  return {sc, c.position, std::atan2(c.first.y(), c.first.x()), parametricCurvature(c)};
}

}  // namespace omni::core

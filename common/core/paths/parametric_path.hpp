#pragma once
// A smooth parametric curve r(p) re-parameterised by arc length through a dense table, the
// shared machinery of the eight-shaped and the sinusoidal reference paths.

#include <functional>
#include <vector>

#include "core/paths/path.hpp"

namespace omni::core {

/// Position r(p) and the derivatives r'(p), r''(p) of a plane curve at one parameter value.
struct CurveSample {
  Vec2 position = Vec2::Zero();
  Vec2 first = Vec2::Zero();   ///< dr/dp
  Vec2 second = Vec2::Zero();  ///< d²r/dp²
};

/// Signed curvature of a parametric curve, κ = (x'y'' − y'x'')/(x'² + y'²)^{3/2}; positive
/// when the curve turns left. Requires r' ≠ 0.
double parametricCurvature(const CurveSample& c);

/// A path given by a regular curve r(p), p ∈ [p_begin, p_end], with analytic derivatives.
/// The arc length s(p) is tabulated at `intervals` + 1 evenly spaced parameter nodes by
/// 5-point Gauss–Legendre integration of |r'(p)|; at(s) finds the node interval by binary
/// search (O(log n)), inverts s(p) there by cubic Hermite interpolation with the exact slope
/// dp/ds = 1/|r'(p)| at both nodes, and evaluates position, heading and curvature from the
/// curve's own derivatives at that p, so the point always lies exactly on the curve and the
/// tangent and curvature are analytic; only the s ↔ p mapping is interpolated.
class ParametricPath : public Path {
 public:
  using Curve = std::function<CurveSample(double p)>;

  /// A closed path requires r(p_end) = r(p_begin) with the same tangent; s then wraps.
  /// Throws std::invalid_argument for a non-finite or empty parameter range, fewer than 16
  /// intervals, a closed curve that does not close, or a curve that is not regular (r' = 0).
  ParametricPath(Curve curve, double p_begin, double p_end, bool closed, int intervals = 4096);

  double length() const override { return arc_.back(); }
  bool closed() const override { return closed_; }
  PathPoint at(double s) const override;

  /// The curve parameter p at arc length s (wrapped or clamped like at()).
  double parameterAt(double s) const;
  /// The arc length s at curve parameter p (p wrapped into the range when closed, clamped when
  /// open), integrated from the table node below p.
  double arcLengthAt(double p) const;

  /// The curve parameter at s = 0 and at s = length().
  double parameterBegin() const { return p_begin_; }
  double parameterEnd() const { return p_end_; }

 private:
  // ∫ |r'(p)| dp over [a, b] by 5-point Gauss–Legendre quadrature.
  double integrateSpeed(double a, double b) const;

  Curve curve_;
  double p_begin_;
  double p_end_;
  bool closed_;
  double dp_;                  // parameter spacing of the table nodes
  std::vector<double> arc_;    // s at node k
  std::vector<double> speed_;  // |r'(p_k)| = ds/dp at node k
};

}  // namespace omni::core

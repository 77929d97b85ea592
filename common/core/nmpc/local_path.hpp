#pragma once
// A reference path seen by the optimiser: its second-order Taylor model around one arc
// length, so that quantities at a nearby arc length s0 + ds can be evaluated with any scalar
// type (double or automatic-differentiation types) with exact first and second derivatives
// at ds = 0. The Path interface gives position, heading and curvature; the curvature's
// derivatives come from central differences (kJetStep1, kJetStep2), as core's CurvatureOrientation does.

#include <cmath>

#include "core/paths/path.hpp"

namespace omni::core {

/// The numerical value of a scalar: itself for double, the innermost value of a (nested)
/// automatic-differentiation scalar.
inline double valueOfScalar(double x) { return x; }
template <class T>
double valueOfScalar(const T& x) {
  return valueOfScalar(x.value());
}

/// Arc-length steps of the curvature's central differences for c' and c'' [m]: small enough
/// that the truncation error is negligible on the eight's 0.1 m tips (where c changes by its
/// own size within a few centimetres), large enough that rounding stays below it.
inline constexpr double kJetStep1 = 2e-4;
inline constexpr double kJetStep2 = 1e-3;

/// Path values at arc length s: position P, heading θ_P, curvature c and its derivatives
/// c' = dc/ds and c'' (zero unless requested); d3c = c''' is 0 (no user needs it).
struct PathJet {
  double s = 0.0;
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
  double curvature = 0.0;
  double dc = 0.0;
  double d2c = 0.0;
  double d3c = 0.0;
};

/// The jet at s; higher_order adds c'' (needed only where c is itself differentiated twice,
/// i.e. for the curvature-led desired orientation's Hessian).
PathJet pathJet(const Path& path, double s, bool higher_order);

/// Arc length of the orthogonal projection of p starting from a guess near it: Newton's
/// method on (p − P(s))·t(s) = 0, falling back to path.project(p, guess) when it does not
/// converge within 0.5 m of the guess or the point is near the centre of curvature.
double projectNear(const Path& path, const Vec2& p, double guess);

/// Path quantities at s0 + ds from the jet at s0, each exact to second order in ds.
template <class T>
struct LocalPathPoint {
  T x;          ///< P_x
  T y;          ///< P_y
  T heading;    ///< θ_P
  T curvature;  ///< c
  T dc;         ///< c'
};

template <class T>
LocalPathPoint<T> evaluateJet(const PathJet& j, const T& ds) {
  using std::cos;
  using std::sin;
  const double ct = std::cos(j.heading);
  const double st = std::sin(j.heading);
  const T half_ds2 = 0.5 * ds * ds;
  // P(s0 + ds) = P + t·ds + ½·c·n·ds², t = (cos θ_P, sin θ_P), n = (−sin θ_P, cos θ_P).
  return {j.position.x() + ct * ds - st * j.curvature * half_ds2,
          j.position.y() + st * ds + ct * j.curvature * half_ds2,
          j.heading + j.curvature * ds + j.dc * half_ds2,
          j.curvature + j.dc * ds + j.d2c * half_ds2,
          j.dc + j.d2c * ds + j.d3c * half_ds2};
}

/// The orthogonal projection of (px, py) on the path near the jet's arc length (the jet
/// must be at the projection of the point's value): the offset ds, the path point there and
/// the signed distance x_n (positive left). Two Newton steps on (p − P(s))·t(s) = 0 in the
/// scalar type make ds exact to second order in the point (each step squares the error).
template <class T>
struct LocalProjection {
  T ds;
  LocalPathPoint<T> point;
  T signed_distance;
};

template <class T>
LocalProjection<T> projectLocally(const PathJet& jet, const T& px, const T& py) {
  using std::cos;
  using std::sin;
  T ds = px * 0.0;  // zero, with px's derivative layout
  for (int it = 0; it < 2; ++it) {
    const LocalPathPoint<T> q = evaluateJet(jet, ds);
    const T tx = cos(q.heading);
    const T ty = sin(q.heading);
    const T dx = px - q.x;
    const T dy = py - q.y;
    const T g = dx * tx + dy * ty;
    // dg/ds = −(1 − c·x_n): floored like (4.4)'s denominator near the centre of curvature.
    T denominator = 1.0 - q.curvature * (ty * (-dx) + tx * dy);
    if (valueOfScalar(denominator) < 0.05) denominator = denominator * 0.0 + 0.05;
    ds = ds + g / denominator;
  }
  const LocalPathPoint<T> q = evaluateJet(jet, ds);
  const T signed_distance = -sin(q.heading) * (px - q.x) + cos(q.heading) * (py - q.y);
  return {ds, q, signed_distance};
}

}  // namespace omni::core

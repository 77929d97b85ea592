#pragma once
// Private to the nmpc module (included only by nmpc_problem.cpp): a forward-mode dual number
// a + b·ε (ε² = 0) as the scalar under Eigen's AutoDiffScalar. AutoDiffScalar over it carries
// the gradient and, in the ε parts, the gradient's derivative along one direction: one pass
// per Hessian column, at about twice the cost of a gradient pass (nesting AutoDiffScalar in
// itself costs ten times that).

#include <cmath>

#include <Eigen/Core>

namespace omni::core::nmpc_detail {

/// a + b·ε with ε² = 0: `v` is the value, `d` its directional derivative.
struct Dual {
  double v = 0.0;
  double d = 0.0;
  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: implicit, as a constant
  Dual(double value, double derivative) : v(value), d(derivative) {}

  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) { d = (d * o.v - v * o.d) / (o.v * o.v); v /= o.v; return *this; }
};

inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
inline Dual operator+(const Dual& a) { return a; }
inline bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
inline bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
inline bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
inline bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
inline bool operator==(const Dual& a, const Dual& b) { return a.v == b.v && a.d == b.d; }
inline bool operator!=(const Dual& a, const Dual& b) { return !(a == b); }

inline Dual sin(const Dual& a) { return {std::sin(a.v), a.d * std::cos(a.v)}; }
inline Dual cos(const Dual& a) { return {std::cos(a.v), -a.d * std::sin(a.v)}; }
inline Dual sqrt(const Dual& a) {
  const double r = std::sqrt(a.v);
  return {r, a.d / (2.0 * r)};
}
inline Dual abs(const Dual& a) { return a.v < 0.0 ? -a : a; }
inline bool isfinite(const Dual& a) { return std::isfinite(a.v) && std::isfinite(a.d); }
/// The value, for the model's value-based branches (local_path.hpp's valueOfScalar).
inline double valueOfScalar(const Dual& a) { return a.v; }

}  // namespace omni::core::nmpc_detail

namespace Eigen {
template <>
struct NumTraits<omni::core::nmpc_detail::Dual> : GenericNumTraits<omni::core::nmpc_detail::Dual> {
  using Real = omni::core::nmpc_detail::Dual;
  using NonInteger = omni::core::nmpc_detail::Dual;
  using Nested = omni::core::nmpc_detail::Dual;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 3
  };
  static inline Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static inline int digits10() { return NumTraits<double>::digits10(); }
};
}  // namespace Eigen

#include "core/filters/parameter_checks.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::core::filters_detail {

void requirePositive(double value, std::string_view name, bool allow_zero) {
  const bool ok = std::isfinite(value) && (allow_zero ? value >= 0.0 : value > 0.0);
  if (!ok) {
    throw std::invalid_argument(std::string(name) + " must be finite and " +
                                (allow_zero ? ">= 0" : "> 0") + ", got " +
                                std::to_string(value));
  }
}

void requireSymmetricPositive(const AxisMatrix& m, std::string_view name, bool allow_singular) {
  if (!m.allFinite()) throw std::invalid_argument(std::string(name) + " must be finite");
  const double scale = m.cwiseAbs().maxCoeff();
  if (std::abs(m(0, 1) - m(1, 0)) > 1e-12 * scale) {
    throw std::invalid_argument(std::string(name) + " must be symmetric");
  }
  const double lmin = minEigenvalue(m);
  if (allow_singular ? lmin < -1e-12 * scale : !(lmin > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be positive " +
                                (allow_singular ? "semi-definite" : "definite"));
  }
}

void requireTimeStep(double dt) {
  if (!std::isfinite(dt) || dt < 0.0) {
    throw std::invalid_argument("dt must be finite and >= 0, got " + std::to_string(dt));
  }
}

namespace {
// Eigenvalues of [a b; b d] are (a + d)/2 ± sqrt(((a − d)/2)² + b²).
double halfSpread(const AxisMatrix& m) {
  const double b = 0.5 * (m(0, 1) + m(1, 0));
  return std::hypot(0.5 * (m(0, 0) - m(1, 1)), b);
}
}  // namespace

double minEigenvalue(const AxisMatrix& m) { return 0.5 * (m(0, 0) + m(1, 1)) - halfSpread(m); }

double maxEigenvalue(const AxisMatrix& m) { return 0.5 * (m(0, 0) + m(1, 1)) + halfSpread(m); }

AxisMatrix symmetrized(const AxisMatrix& m) { return 0.5 * (m + m.transpose()); }

}  // namespace omni::core::filters_detail

#pragma once
// Validation and small 2×2 helpers shared by the filters of this module (internal).

#include <string_view>

#include "core/filters/constant_velocity.hpp"

namespace omni::core::filters_detail {

/// Throws std::invalid_argument unless value is finite and > 0 (or ≥ 0 when allow_zero).
void requirePositive(double value, std::string_view name, bool allow_zero = false);
/// Throws std::invalid_argument unless m is finite, symmetric and positive definite
/// (positive semi-definite when allow_singular).
void requireSymmetricPositive(const AxisMatrix& m, std::string_view name,
                              bool allow_singular = false);
/// Throws std::invalid_argument unless dt is finite and ≥ 0.
void requireTimeStep(double dt);

/// Smallest eigenvalue of the symmetric part of a 2×2 matrix (closed form).
double minEigenvalue(const AxisMatrix& m);
/// Largest eigenvalue of the symmetric part of a 2×2 matrix (closed form).
double maxEigenvalue(const AxisMatrix& m);
/// (m + mᵀ)/2: removes the rounding asymmetry a covariance picks up in products.
AxisMatrix symmetrized(const AxisMatrix& m);

}  // namespace omni::core::filters_detail

#pragma once
// The sinusoidal reference path of the dribbling experiment (ch. 7.4).

#include <numbers>

#include "core/paths/parametric_path.hpp"

namespace omni::core {

/// The open path x = p, y = sin 1.5p for p ∈ [p_begin, p_end] (ch. 7.4), parameterised by
/// arc length. The thesis gives no range; the default is one full period (4π/3 ≈ 4.19 m in x)
/// centred on the origin, which fits the 5.1 m long laboratory field the eight is centred in.
class SinusoidPath final : public ParametricPath {
 public:
  /// Throws std::invalid_argument unless p_begin < p_end, both finite, at most 100 apart.
  explicit SinusoidPath(double p_begin = -2.0 * std::numbers::pi / 3.0,
                        double p_end = 2.0 * std::numbers::pi / 3.0);
};

}  // namespace omni::core

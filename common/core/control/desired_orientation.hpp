#pragma once
// Desired-orientation laws of the ch. 4.4 experiments: a constant world angle, and an angle
// that leads the path tangent in proportion to the centripetal acceleration c·v_d² (4.29).

#include "core/paths/path.hpp"

namespace omni::core {

/// A desired orientation θ_d and its rate θ̇_d, the inputs the rotation PD needs.
struct OrientationReference {
  double angle = 0.0;  ///< θ_d, wrapped to (−π, π] [rad]
  double rate = 0.0;   ///< θ̇_d [rad/s]
};

/// Constant desired orientation (the first ch. 4.4 experiment uses 0): θ_d = angle, θ̇_d = 0.
OrientationReference constantOrientation(double angle);

/// Parameters of the curvature-led orientation (4.29).
struct CurvatureOrientationParams {
  double coefficient = 0.9;  ///< a in θ_d = θ_P + a·c·v_d² [s²/m]; ch. 4.4 uses 0.9
  /// Arc-length step of the central difference for dc/ds [m]. Its error grows with h²; at the
  /// eight's 0.1 m tips (c ≈ 10 1/m) it is 0.2 % of θ̇_d for 1 mm and 19 % for 1 cm.
  double curvature_step = 1e-3;
};

/// θ_d = θ_P + a·c·v_d² at the reference point s; (4.29). Its rate follows the reference point:
/// θ̇_d = ṡ·(c + a·v_d²·dc/ds) with dc/ds from a central difference along the path, since the
/// Path interface gives c but not its derivative. θ_P and c are read at the reference point of
/// the translation controller (Q for orthogonal projection, the virtual vehicle otherwise).
class CurvatureOrientation {
 public:
  /// Throws std::invalid_argument unless coefficient is finite and curvature_step is finite
  /// and > 0.
  explicit CurvatureOrientation(const CurvatureOrientationParams& params = {});

  OrientationReference evaluate(const Path& path, double s, double s_dot,
                                double desired_speed) const;

  const CurvatureOrientationParams& params() const { return params_; }

 private:
  CurvatureOrientationParams params_;
};

}  // namespace omni::core

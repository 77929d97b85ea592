#pragma once
// The rotation task of the dribbling strategy (thesis ch. 7.3.3): while E follows the path,
// the robot turns its front by Δθ towards the inside of the curve, so that the inertial
// acceleration −c·v²·sin Δθ presses the ball into the dribbler. Δθ grows with the centripetal
// acceleration c·v_d² (7.22).

namespace omni::core {

/// k_θ of (7.22) used in the thesis' experiments (ch. 7.4, thesis.md line 1888).
inline constexpr double kThesisDribbleOrientationGain = 0.2;

/// Desired robot orientation while dribbling: θ^d = θ_P + k_θ·c·v_d² (7.23).
class DribbleOrientation {
 public:
  /// k_θ [rad·s²/m]: radians of deviation per m/s² of centripetal acceleration; finite and
  /// ≥ 0 (the thesis asks for a positive gain; 0 keeps the robot on the tangent).
  explicit DribbleOrientation(double k_theta = kThesisDribbleOrientationGain);

  double gain() const { return k_theta_; }

  /// (7.22) Δθ = k_θ·c·v_d², limited to [−π/2, π/2]: the robot can only push the ball, so the
  /// thesis bounds Δθ to that interval (text after (7.21)).
  double deviation(double curvature, double desired_speed) const;

  /// (7.23) θ^d = θ_P + Δθ, wrapped to (−π, π].
  double desiredOrientation(double path_heading, double curvature, double desired_speed) const;

 private:
  double k_theta_;
};

}  // namespace omni::core

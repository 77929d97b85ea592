#pragma once
// Orientation control of the omnidirectional robot (thesis ch. 4.3): a PD law on the
// orientation error, saturated by the dynamic bounds that translation priority leaves for ω.
//
// Reading of ė_θ: ė_θ = θ̇_d − ω_measured, the desired orientation rate minus the measured
// rotation rate (odometry or gyro). With this reading the loop over the ideal plant θ̇ = k_a·ω
// has exactly the pole −k_a k1/(1 + k_a k1 k2) and the zero −1/k2 the thesis quotes, and over
// the actuator (3.21) the root-locus bound k2 > 0.0515. A caller without a rate measurement may
// pass the finite difference of θ over the last cycle as measured_rate.
//
// The thesis' gains rely on that actuator lag. Over an ideal integrator sampled at any cycle,
// with the rate one cycle old (or the finite difference), the loop's characteristic polynomial
// z² + (k1k2 − 1 + k1·dt)z − k1k2 has root product −k1k2, so it is unstable for k1·k2 ≥ 1
// (k1 = 4.15, k2 = 3 gives 12.45): a simulator without (3.21) must not use them.

#include <limits>

namespace omni::core {

/// Smallest derivative gain k2 for which the orientation loop with the actuator dynamics (3.21)
/// is stable for every saturation gain k_a ∈ (0, 1] and every k1 > 0 (ch. 4.3, fig. 4.7).
inline constexpr double kMinStableDerivativeGain = 0.0515;

/// The saturation (4.26): x clamped to [l_b, u_b]. When the bounds are inverted (l_b > u_b, no ω
/// keeps every wheel within its limit) it returns their midpoint: every wheel's admissible
/// interval has the same width 2q̇_m/L_w, so the midpoint of the largest lower and the
/// smallest upper bound minimises the worst wheel's excess.
double saturate(double x, double lower_bound, double upper_bound);

/// Gains of (4.25). The defaults are the ch. 4.4 experiments' (k1 = 4.15, k2 = 3).
struct RotationPdParams {
  double k1 = 4.15;  ///< proportional gain [1/s], > 0
  double k2 = 3.0;   ///< derivative gain [s], ≥ 0
  /// Reject k2 ≤ kMinStableDerivativeGain (the stability condition of ch. 4.3).
  bool enforce_stability_condition = true;
};

/// Inputs of one PD evaluation. Angles in rad, rates in rad/s, bounds from the translation-
/// priority saturation (±infinity for none).
struct RotationPdInput {
  double theta = 0.0;               ///< measured orientation θ
  double theta_desired = 0.0;       ///< θ_d
  double theta_desired_rate = 0.0;  ///< θ̇_d
  double measured_rate = 0.0;       ///< measured rotation rate θ̇ (or its finite difference)
  double lower_bound = -std::numeric_limits<double>::infinity();  ///< l_b of (4.26)
  double upper_bound = std::numeric_limits<double>::infinity();   ///< u_b of (4.26)
};

/// Result of one PD evaluation.
struct RotationPdOutput {
  double omega = 0.0;        ///< commanded rotation rate after (4.26) [rad/s]
  double unsaturated = 0.0;  ///< (4.25) before saturation [rad/s]
  double error = 0.0;        ///< e_θ = wrap(θ_d − θ) ∈ (−π, π]
  double error_rate = 0.0;   ///< ė_θ = θ̇_d − θ̇_measured
  bool saturated = false;    ///< the bounds changed the command
};

/// The saturated PD orientation controller ω = sat(k1(e_θ + k2 ė_θ)); (4.25–4.26). Stateless.
/// The error is wrapped, so the robot always turns the short way round.
class RotationPd {
 public:
  /// Throws std::invalid_argument unless k1 > 0 and k2 ≥ 0 (finite), and, with
  /// enforce_stability_condition, k2 > kMinStableDerivativeGain.
  explicit RotationPd(const RotationPdParams& params = {});

  RotationPdOutput compute(const RotationPdInput& input) const;

  const RotationPdParams& params() const { return params_; }

 private:
  RotationPdParams params_;
};

}  // namespace omni::core

#pragma once
// The H∞ filter of thesis ch. 6.3 for the constant-velocity ball model (6.9–6.10), with
// L_k = I (z_k = x_k, ch. 6.4). It bounds the energy gain from the unknown disturbances
// (initial error, w, v) to the weighted estimation error by 1/γ, provided its existence
// condition holds at every step; the condition is checked and reported at every update.

#include "core/filters/axis_filter.hpp"

namespace omni::core {

/// Parameters of one axis' H∞ filter. The defaults are the thesis' x-axis values (ch. 6.5).
struct HInfAxisParams {
  /// γ: the guaranteed energy gain is < 1/γ. Must be finite and ≥ 0 (γ = 0 gives the
  /// Kalman filter with covariances W, V, which the thesis excludes but which is a useful limit).
  double gamma = 2.0;
  /// Q_k, the weight of the estimation error in the performance measure J (Q̄ = Q since
  /// L = I); must be symmetric positive semi-definite.
  AxisMatrix error_weight = AxisMatrix{{0.01, 0.0}, {0.0, 0.01}};
  /// W_k, the weight of the scalar process noise (an acceleration, entering through B); > 0.
  double process_weight = 1.0;
  /// V_k, the weight of the measurement noise; > 0.
  double measurement_weight = 10.0;
  /// P0, the weight of the initial estimation error; must be symmetric positive definite.
  AxisMatrix initial_weight = AxisMatrix{{30.0, 0.0}, {0.0, 2.0}};

  /// Thesis x-axis values (thesis.md line 1636): γ = 2.0, P0 = diag(30, 2), Q = diag(0.01, 0.01),
  /// W = 1, V = 10. P0 is the diagonal of the printed non-symmetric matrix (ERRATA, 6.x).
  /// At T = 20 ms these values violate the existence condition during the first second.
  static HInfAxisParams thesisX();
  /// Thesis y-axis values (line 1638): γ = 1.5, P0 = diag(10, 0.8), Q = diag(0.1, 0.1),
  /// W = 10, V = 1. P0 is the diagonal of the printed non-symmetric matrix (ERRATA, 6.x).
  /// At T = 20 ms these values violate the existence condition during the first second.
  static HInfAxisParams thesisY();
};

/// H∞ filter for one axis (ch. 6.3, the linear-quadratic-game solution of [150]).
///
/// update(y) computes S = P⁻¹ − γQ̄ + CᵀV⁻¹C. When S is positive definite (the existence
/// condition) it corrects with P⁺ = S⁻¹ and K = P⁺CᵀV⁻¹; predict(dt) then propagates
/// x⁻ = A x⁺, P⁻ = A P⁺ Aᵀ + B W Bᵀ. When S is not positive definite the game has no
/// solution at this step: the update reports kConditionViolated, counts it, and falls back to
/// the γ = 0 correction (the Kalman correction with covariances W, V), which always exists,
/// keeps P symmetric positive definite and lets the filter recover when the condition holds
/// again. The 1/γ bound is guaranteed only over stretches without violations.
class HInfFilter final : public AxisFilter {
 public:
  /// Throws std::invalid_argument when a parameter is out of range.
  explicit HInfFilter(const HInfAxisParams& params = {},
                      const AxisVector& initial_state = AxisVector::Zero());

  void predict(double dt) override;
  StepStatus update(double measured_position) override;

  const AxisVector& state() const override { return x_; }
  const AxisMatrix& covariance() const override { return p_; }
  std::size_t conditionViolations() const override { return violations_; }
  void reset(const AxisVector& state) override;
  std::unique_ptr<AxisFilter> clone() const override;

  /// False when the latest update violated the existence condition (true before any update).
  bool lastStepValid() const { return last_valid_; }
  /// Smallest eigenvalue of S at the latest update: the distance from the existence boundary.
  double lastConditionMargin() const { return last_margin_; }
  /// Gain K of the latest update (zero before the first one).
  const AxisVector& gain() const { return k_; }
  const HInfAxisParams& params() const { return params_; }

 private:
  HInfAxisParams params_;
  AxisVector x_;
  AxisMatrix p_;
  AxisVector k_ = AxisVector::Zero();
  std::size_t violations_ = 0;
  bool last_valid_ = true;
  double last_margin_ = 0.0;
};

}  // namespace omni::core

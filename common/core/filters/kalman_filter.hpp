#pragma once
// The Kalman filter of thesis ch. 6.2 for the constant-velocity ball model (6.9–6.10).

#include "core/filters/axis_filter.hpp"

namespace omni::core {

/// Parameters of one axis' Kalman filter. The defaults are the thesis' x-axis values (ch. 6.5),
/// which the thesis found by trial and error for its camera data.
struct KalmanAxisParams {
  /// σ_w² of p(w) ~ N(0, σ_w²) (6.1): the variance of the acceleration that (6.9) treats as noise
  /// [m²/s⁴]; Q = B σ_w² Bᵀ. Must be finite and ≥ 0.
  double accel_variance = 0.01;
  /// σ_v² of p(v) ~ N(0, σ_v²) (6.2) [m²]; must be finite and > 0.
  double measurement_variance = 0.0001;
  /// Initial error covariance P0; must be symmetric positive definite.
  AxisMatrix initial_covariance = AxisMatrix{{0.01, 0.0}, {0.0, 0.005}};

  /// Thesis x-axis values (thesis.md line 1642): σ_w² = 0.01, σ_v² = 0.0001,
  /// P0 = diag(0.01, 0.005), the diagonal of the printed non-symmetric P0 (ERRATA, 6.x).
  static KalmanAxisParams thesisX();
  /// Thesis y-axis values (line 1644): σ_w² = 1, σ_v² = 0.0001, P0 = diag(0.01, 0.005), the
  /// diagonal of the printed non-symmetric P0 (ERRATA, 6.x).
  static KalmanAxisParams thesisY();
};

/// Kalman filter for one axis: prediction x⁻ = A x, P⁻ = A P Aᵀ + Q, then the correction
/// (6.4–6.6). Minimum-variance when w and v are Gaussian with the given variances.
class KalmanFilter final : public AxisFilter {
 public:
  /// Throws std::invalid_argument when a parameter is out of range.
  explicit KalmanFilter(const KalmanAxisParams& params = {},
                        const AxisVector& initial_state = AxisVector::Zero());

  void predict(double dt) override;
  StepStatus update(double measured_position) override;

  const AxisVector& state() const override { return x_; }
  const AxisMatrix& covariance() const override { return p_; }
  std::size_t conditionViolations() const override { return 0; }
  void reset(const AxisVector& state) override;
  std::unique_ptr<AxisFilter> clone() const override;

  /// Gain K of the latest update (zero before the first one).
  const AxisVector& gain() const { return k_; }
  const KalmanAxisParams& params() const { return params_; }

 private:
  KalmanAxisParams params_;
  AxisVector x_;
  AxisMatrix p_;
  AxisVector k_ = AxisVector::Zero();
};

}  // namespace omni::core

#pragma once
// The interface the environment model uses to track one axis of the ball, so that the Kalman
// filter (ch. 6.2) and the H∞ filter (ch. 6.3) can be selected by configuration.

#include <cstddef>
#include <memory>

#include "core/filters/constant_velocity.hpp"

namespace omni::core {

/// Outcome of one measurement update.
enum class StepStatus {
  kOk,                    ///< the measurement was used as the filter prescribes
  kConditionViolated,     ///< H∞ existence condition failed; a defined fallback was used
  kMeasurementRejected,   ///< the measurement was not finite; the state was left unchanged
};

/// A recursive estimator of one axis' [position; velocity] under model (6.9–6.10).
/// predict(dt) advances the estimate by dt; update(y) corrects it with a measured position.
class AxisFilter {
 public:
  virtual ~AxisFilter() = default;

  /// Time update over dt ≥ 0 [s]; throws std::invalid_argument for a negative or non-finite dt.
  virtual void predict(double dt) = 0;
  /// Measurement update with a measured position [m].
  virtual StepStatus update(double measured_position) = 0;

  /// Current estimate [p; ṗ].
  virtual const AxisVector& state() const = 0;
  /// Current P: the error covariance (Kalman) or the Riccati matrix of the game (H∞).
  virtual const AxisMatrix& covariance() const = 0;
  /// Number of updates whose H∞ existence condition failed over the filter's lifetime (reset
  /// keeps it; always 0 for a Kalman filter).
  virtual std::size_t conditionViolations() const = 0;

  /// Restarts at the given estimate with P back to its initial value P0.
  virtual void reset(const AxisVector& state) = 0;
  /// A copy of this filter with its full state.
  virtual std::unique_ptr<AxisFilter> clone() const = 0;

 protected:
  AxisFilter() = default;
  AxisFilter(const AxisFilter&) = default;
  AxisFilter& operator=(const AxisFilter&) = default;
};

}  // namespace omni::core

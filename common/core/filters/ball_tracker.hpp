#pragma once
// Two-axis ball tracker: one per-axis filter for x and one for y, as in thesis ch. 6.5 (there
// in the robot frame; the tracker itself does not care which frame the positions are in).

#include <memory>

#include "core/filters/axis_filter.hpp"
#include "core/filters/hinf_filter.hpp"
#include "core/filters/kalman_filter.hpp"

namespace omni::core {

/// Which estimator the tracker runs on both axes.
enum class FilterKind { kKalman, kHInfinity };

/// Configuration of a BallTracker; the defaults are the thesis' parameters (ch. 6.5) and the
/// H∞ filter, the one the thesis adopts for the robots.
struct BallTrackerConfig {
  FilterKind kind = FilterKind::kHInfinity;
  KalmanAxisParams kalman_x = KalmanAxisParams::thesisX();
  KalmanAxisParams kalman_y = KalmanAxisParams::thesisY();
  HInfAxisParams hinf_x = HInfAxisParams::thesisX();
  HInfAxisParams hinf_y = HInfAxisParams::thesisY();
};

/// A per-axis filter of the given kind, starting at initial_state. Throws
/// std::invalid_argument when the selected parameters are out of range.
std::unique_ptr<AxisFilter> makeAxisFilter(FilterKind kind, const KalmanAxisParams& kalman,
                                           const HInfAxisParams& hinf,
                                           const AxisVector& initial_state = AxisVector::Zero());

/// Ball position and velocity estimate in the plane.
struct BallEstimate {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

/// Per-axis statuses of one BallTracker update.
struct BallUpdateStatus {
  StepStatus x = StepStatus::kOk;
  StepStatus y = StepStatus::kOk;
  bool ok() const { return x == StepStatus::kOk && y == StepStatus::kOk; }
};

/// Tracks a ball with two independent per-axis filters. It starts uninitialised: predict()
/// does nothing until the first finite measurement, which sets the position to the measurement,
/// the velocity to zero and P to P0 (the thesis leaves x̂_0 open; a measured position is the
/// best prior there is, and no velocity is known).
class BallTracker {
 public:
  /// Throws std::invalid_argument when the selected filter's parameters are out of range.
  explicit BallTracker(const BallTrackerConfig& config = {});
  BallTracker(const BallTracker& other);
  BallTracker& operator=(const BallTracker& other);
  BallTracker(BallTracker&&) noexcept = default;
  BallTracker& operator=(BallTracker&&) noexcept = default;
  ~BallTracker() = default;

  /// Advances both axes by dt ≥ 0 [s].
  void predict(double dt);
  /// Corrects both axes with a measured position [m].
  BallUpdateStatus update(const Eigen::Vector2d& measured_position);
  /// The current estimate (zero before the first measurement).
  BallEstimate state() const;
  bool initialized() const { return initialized_; }
  /// Back to the uninitialised tracker (the filters' violation counters are kept).
  void reset();

  const AxisFilter& xFilter() const { return *x_; }
  const AxisFilter& yFilter() const { return *y_; }
  FilterKind kind() const { return kind_; }

 private:
  FilterKind kind_;
  std::unique_ptr<AxisFilter> x_;
  std::unique_ptr<AxisFilter> y_;
  bool initialized_ = false;
};

}  // namespace omni::core

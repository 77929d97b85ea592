#include "core/filters/ball_tracker.hpp"

#include "core/filters/parameter_checks.hpp"

namespace omni::core {

std::unique_ptr<AxisFilter> makeAxisFilter(FilterKind kind, const KalmanAxisParams& kalman,
                                           const HInfAxisParams& hinf,
                                           const AxisVector& initial_state) {
  if (kind == FilterKind::kKalman) return std::make_unique<KalmanFilter>(kalman, initial_state);
  return std::make_unique<HInfFilter>(hinf, initial_state);
}

BallTracker::BallTracker(const BallTrackerConfig& config)
    : kind_(config.kind),
      x_(makeAxisFilter(config.kind, config.kalman_x, config.hinf_x)),
      y_(makeAxisFilter(config.kind, config.kalman_y, config.hinf_y)) {}

BallTracker::BallTracker(const BallTracker& other)
    : kind_(other.kind_),
      x_(other.x_->clone()),
      y_(other.y_->clone()),
      initialized_(other.initialized_) {}

BallTracker& BallTracker::operator=(const BallTracker& other) {
  if (this != &other) *this = BallTracker(other);
  return *this;
}

void BallTracker::predict(double dt) {
  filters_detail::requireTimeStep(dt);  // a bad dt is an error before the start, too
  if (!initialized_) return;
  x_->predict(dt);
  y_->predict(dt);
}

BallUpdateStatus BallTracker::update(const Eigen::Vector2d& measured_position) {
  if (!initialized_) {
    if (!measured_position.allFinite()) {
      return {StepStatus::kMeasurementRejected, StepStatus::kMeasurementRejected};
    }
    x_->reset({measured_position.x(), 0.0});
    y_->reset({measured_position.y(), 0.0});
    initialized_ = true;
    return {};
  }
  return {x_->update(measured_position.x()), y_->update(measured_position.y())};
}

BallEstimate BallTracker::state() const {
  return {{x_->state()(0), y_->state()(0)}, {x_->state()(1), y_->state()(1)}};
}

void BallTracker::reset() {
  x_->reset(AxisVector::Zero());
  y_->reset(AxisVector::Zero());
  initialized_ = false;
}

}  // namespace omni::core

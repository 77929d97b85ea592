#include "core/filters/kalman_filter.hpp"

#include <cmath>
#include <stdexcept>

#include "core/filters/parameter_checks.hpp"

namespace omni::core {

namespace cv = constant_velocity;
using filters_detail::requirePositive;
using filters_detail::requireSymmetricPositive;

// Thesis ch. 6.5 (thesis.md lines 1642–1644), "chosen by trial and error". p(w) ~ N(0, σ²)
// is read as a variance, as in (6.1). The printed P0 matrices are not symmetric
// ([0.01 0.0001; 0.003 0.005] and [0.01 0.0001; 0.01 0.005]); a covariance must be, so the
// off-diagonals are taken as conversion noise and only the diagonals are used (ERRATA, 6.x).
KalmanAxisParams KalmanAxisParams::thesisX() {
  return {.accel_variance = 0.01,
          .measurement_variance = 0.0001,
          .initial_covariance = AxisMatrix{{0.01, 0.0}, {0.0, 0.005}}};
}

KalmanAxisParams KalmanAxisParams::thesisY() {
  return {.accel_variance = 1.0,
          .measurement_variance = 0.0001,
          .initial_covariance = AxisMatrix{{0.01, 0.0}, {0.0, 0.005}}};
}

KalmanFilter::KalmanFilter(const KalmanAxisParams& params, const AxisVector& initial_state)
    : params_(params), x_(initial_state), p_(params.initial_covariance) {
  requirePositive(params.accel_variance, "KalmanAxisParams::accel_variance", true);
  requirePositive(params.measurement_variance, "KalmanAxisParams::measurement_variance");
  requireSymmetricPositive(params.initial_covariance, "KalmanAxisParams::initial_covariance");
  if (!initial_state.allFinite()) {
    throw std::invalid_argument("KalmanFilter initial_state must be finite");
  }
}

void KalmanFilter::predict(double dt) {
  filters_detail::requireTimeStep(dt);
  const AxisMatrix a = cv::transition(dt);
  x_ = a * x_;  // prediction step (ch. 6.2), no known input u: it is part of w (6.9)
  p_ = filters_detail::symmetrized(a * p_ * a.transpose() +
                                   cv::processCovariance(dt, params_.accel_variance));
}

StepStatus KalmanFilter::update(double measured_position) {
  if (!std::isfinite(measured_position)) return StepStatus::kMeasurementRejected;
  const AxisRow c = cv::measurement();
  const double innovation_variance = c * p_ * c.transpose() + params_.measurement_variance;
  k_ = p_ * c.transpose() / innovation_variance;                    // (6.4)
  x_ += k_ * (measured_position - c * x_);                          // (6.5)
  // (6.6) in Joseph form: equal to (I − KC)P⁻ for the gain (6.4), but it stays symmetric
  // positive definite under rounding.
  const AxisMatrix i_kc = AxisMatrix::Identity() - k_ * c;
  p_ = filters_detail::symmetrized(i_kc * p_ * i_kc.transpose() +
                                   params_.measurement_variance * k_ * k_.transpose());
  return StepStatus::kOk;
}

void KalmanFilter::reset(const AxisVector& state) {
  x_ = state;
  p_ = params_.initial_covariance;
  k_.setZero();
}

std::unique_ptr<AxisFilter> KalmanFilter::clone() const {
  return std::make_unique<KalmanFilter>(*this);
}

}  // namespace omni::core

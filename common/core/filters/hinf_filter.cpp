#include "core/filters/hinf_filter.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "core/filters/parameter_checks.hpp"

namespace omni::core {

namespace cv = constant_velocity;
using filters_detail::requirePositive;
using filters_detail::requireSymmetricPositive;
using filters_detail::symmetrized;

// Thesis ch. 6.5 (thesis.md lines 1636–1638), the same for the linear and the circular
// experiment. The printed P0 matrices are not symmetric ([30 0.004; 30 2] and
// [10 0.05; 30 0.8]); the weight of the initial error must be symmetric positive definite, so
// the off-diagonals are taken as conversion noise and only the diagonals are used (ERRATA, 6.x).
// W and V are scalars because w (an acceleration through B) and v are scalars in (6.9–6.10).
HInfAxisParams HInfAxisParams::thesisX() {
  return {.gamma = 2.0,
          .error_weight = AxisMatrix{{0.01, 0.0}, {0.0, 0.01}},
          .process_weight = 1.0,
          .measurement_weight = 10.0,
          .initial_weight = AxisMatrix{{30.0, 0.0}, {0.0, 2.0}}};
}

HInfAxisParams HInfAxisParams::thesisY() {
  return {.gamma = 1.5,
          .error_weight = AxisMatrix{{0.1, 0.0}, {0.0, 0.1}},
          .process_weight = 10.0,
          .measurement_weight = 1.0,
          .initial_weight = AxisMatrix{{10.0, 0.0}, {0.0, 0.8}}};
}

HInfFilter::HInfFilter(const HInfAxisParams& params, const AxisVector& initial_state)
    : params_(params), x_(initial_state), p_(params.initial_weight) {
  requirePositive(params.gamma, "HInfAxisParams::gamma", true);
  requireSymmetricPositive(params.error_weight, "HInfAxisParams::error_weight", true);
  requirePositive(params.process_weight, "HInfAxisParams::process_weight");
  requirePositive(params.measurement_weight, "HInfAxisParams::measurement_weight");
  requireSymmetricPositive(params.initial_weight, "HInfAxisParams::initial_weight");
  if (!initial_state.allFinite()) {
    throw std::invalid_argument("HInfFilter initial_state must be finite");
  }
}

void HInfFilter::predict(double dt) {
  filters_detail::requireTimeStep(dt);
  const AxisMatrix a = cv::transition(dt);
  x_ = a * x_;
  // P_{k+1} = A P⁺ Aᵀ + B W Bᵀ, the second half of the Riccati recursion of ch. 6.3.
  p_ = symmetrized(a * p_ * a.transpose() + cv::processCovariance(dt, params_.process_weight));
}

// Ch. 6.3 writes the recursion as H_k = A P (I − γQ̄P + CᵀV⁻¹CP)⁻¹ CᵀV⁻¹ together with
// x̂_k = A x̂_{k−1} + H_k (y_k − C A x̂_{k−1}), which mixes the predictor form of [150] (whose
// gain carries the A) with a filtered-form innovation. This code splits the predictor form of
// [150] into a correction with K = P (I − γQ̄P + CᵀV⁻¹CP)⁻¹ CᵀV⁻¹ and the prediction x⁻ = A x⁺,
// so that A x⁺ is exactly [150]'s x̂_{k+1}, and γ = 0 gives the Kalman filter.
// P (I − γQ̄P + CᵀV⁻¹CP)⁻¹ = (P⁻¹ − γQ̄ + CᵀV⁻¹C)⁻¹ = S⁻¹, so S carries both the gain and the
// existence condition S > 0 (ERRATA, 6.x).
StepStatus HInfFilter::update(double measured_position) {
  if (!std::isfinite(measured_position)) return StepStatus::kMeasurementRejected;
  const AxisRow c = cv::measurement();
  const AxisMatrix information =
      symmetrized(p_.inverse()) + c.transpose() * c / params_.measurement_weight;
  const AxisMatrix s = information - params_.gamma * params_.error_weight;
  last_margin_ = filters_detail::minEigenvalue(s);
  // A margin that vanishes against the information's own scale is rounding, not a solution:
  // S⁻¹ would be meaningless there.
  last_valid_ = last_margin_ > 1e-9 * filters_detail::maxEigenvalue(information);
  if (!last_valid_) ++violations_;
  const AxisMatrix p_post = symmetrized((last_valid_ ? s : information).inverse());
  k_ = p_post * c.transpose() / params_.measurement_weight;
  x_ += k_ * (measured_position - c * x_);
  p_ = p_post;
  return last_valid_ ? StepStatus::kOk : StepStatus::kConditionViolated;
}

void HInfFilter::reset(const AxisVector& state) {
  x_ = state;
  p_ = params_.initial_weight;
  k_.setZero();
  last_valid_ = true;
  last_margin_ = 0.0;
}

std::unique_ptr<AxisFilter> HInfFilter::clone() const {
  return std::make_unique<HInfFilter>(*this);
}

}  // namespace omni::core

#include "environment_model/ball_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omni::environment_model {
namespace {

double seconds(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }

}  // namespace

BallModel::BallModel(const BallModelParams& params) : params_(params), tracker_(params.tracker) {
  if (!(std::isfinite(params.timeout_s) && params.timeout_s > 0.0)) {
    throw std::invalid_argument("BallModel: timeout must be finite and > 0");
  }
  if (!(std::isfinite(params.gate_m) && params.gate_m > 0.0)) {
    throw std::invalid_argument("BallModel: gate must be finite and > 0");
  }
  if (params.reacquire_frames < 1) {
    throw std::invalid_argument("BallModel: reacquire_frames must be >= 1");
  }
}

bool BallModel::tracking(std::int64_t t_ns) const {
  return tracker_.initialized() && last_measurement_ns_ &&
         seconds(t_ns - *last_measurement_ns_) < params_.timeout_s;
}

core::Vec2 BallModel::predictedPosition(std::int64_t t_ns) const {
  const core::BallEstimate s = tracker_.state();
  const double dt = std::max(0.0, seconds(t_ns - last_measurement_ns_.value_or(t_ns)));
  return s.position + s.velocity * dt;
}

BallUpdate BallModel::measure(const std::vector<WorldBallCandidate>& candidates,
                              std::int64_t stamp_ns) {
  if (last_measurement_ns_ && stamp_ns < *last_measurement_ns_) return BallUpdate::kStale;
  if (candidates.empty()) return BallUpdate::kNoCandidate;

  const bool established = tracking(stamp_ns);
  const core::Vec2 prediction = established ? predictedPosition(stamp_ns) : core::Vec2::Zero();
  const WorldBallCandidate* best = nullptr;
  const WorldBallCandidate* best_outside = nullptr;
  for (const WorldBallCandidate& c : candidates) {
    const bool inside = !established || (c.position - prediction).norm() <= params_.gate_m ||
                        (c.position - last_measured_).norm() <= params_.gate_m;
    const WorldBallCandidate*& slot = inside ? best : best_outside;
    if (slot == nullptr || c.confidence > slot->confidence) slot = &c;
  }
  BallUpdate result = BallUpdate::kUpdated;
  bool restart = !established;
  if (best == nullptr) {
    if (++gated_frames_ < params_.reacquire_frames) return BallUpdate::kGatedOut;
    best = best_outside;
    restart = true;
    result = BallUpdate::kRestarted;
  }
  gated_frames_ = 0;

  if (restart) {
    tracker_.reset();  // a new track: nothing carried over from the old one
  } else {
    tracker_.predict(seconds(stamp_ns - *last_measurement_ns_));
  }
  tracker_.update(best->position);
  last_measurement_ns_ = stamp_ns;
  last_confidence_ = best->confidence;
  last_measured_ = best->position;
  return result;
}

msg::BallEstimate BallModel::estimate(std::int64_t t_ns) const {
  msg::BallEstimate out;
  if (!tracking(t_ns)) {
    out.valid(false);
    out.position(msg::Vec2{});
    out.velocity(msg::Vec2{});
    out.confidence(0.0);
    return out;
  }
  const core::Vec2 p = predictedPosition(t_ns);
  const core::Vec2 v = tracker_.state().velocity;
  const double age = std::max(0.0, seconds(t_ns - *last_measurement_ns_));
  msg::Vec2 position;
  position.x(p.x());
  position.y(p.y());
  msg::Vec2 velocity;
  velocity.x(v.x());
  velocity.y(v.y());
  out.valid(true);
  out.position(position);
  out.velocity(velocity);
  out.confidence(std::clamp(last_confidence_ * (1.0 - age / params_.timeout_s), 0.0, 1.0));
  return out;
}

std::size_t BallModel::conditionViolations() const {
  return tracker_.xFilter().conditionViolations() + tracker_.yFilter().conditionViolations();
}

}  // namespace omni::environment_model

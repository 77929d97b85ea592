#include "environment_model/ball_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omni::environment_model {
namespace {

double seconds(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

bool filterHealthy(const core::AxisFilter& f) {
  const core::AxisMatrix& p = f.covariance();
  return f.state().allFinite() && p.allFinite() && p.cwiseAbs().maxCoeff() <= kMaxCovariance;
}

}  // namespace

BallModel::BallModel(const BallModelParams& params) : params_(params), tracker_(params.tracker) {
  if (!positiveFinite(params.timeout_s)) {
    throw std::invalid_argument("BallModel: timeout must be finite and > 0");
  }
  if (!positiveFinite(params.gate_m)) {
    throw std::invalid_argument("BallModel: gate must be finite and > 0");
  }
  if (params.reacquire_frames < 1) {
    throw std::invalid_argument("BallModel: reacquire_frames must be >= 1");
  }
  if (!(positiveFinite(params.bounds.x()) && positiveFinite(params.bounds.y()))) {
    throw std::invalid_argument("BallModel: bounds must be finite and > 0");
  }
  if (!(std::isfinite(params.bounds_margin_m) && params.bounds_margin_m >= 0.0)) {
    throw std::invalid_argument("BallModel: bounds margin must be finite and >= 0");
  }
  if (!positiveFinite(params.max_speed)) {
    throw std::invalid_argument("BallModel: max_speed must be finite and > 0");
  }
  pending_.reserve(static_cast<std::size_t>(params.reacquire_frames));
}

bool BallModel::tracking(std::int64_t t_ns) const {
  return tracker_.initialized() && last_measurement_ns_ &&
         seconds(t_ns - *last_measurement_ns_) < params_.timeout_s;
}

bool BallModel::plausible(const WorldBallCandidate& c) const {
  const double m = params_.bounds_margin_m;
  return c.position.allFinite() && std::abs(c.position.x()) <= params_.bounds.x() + m &&
         std::abs(c.position.y()) <= params_.bounds.y() + m;
}

bool BallModel::healthy(const core::Vec2& prior, const core::Vec2& used) const {
  if (!filterHealthy(tracker_.xFilter()) || !filterHealthy(tracker_.yFilter())) return false;
  const core::BallEstimate s = tracker_.state();
  const double miss = (s.position - used).norm();
  return s.velocity.norm() <= kDivergenceFactor * params_.max_speed &&
         (miss <= params_.gate_m || miss <= (prior - used).norm()) &&
         plausible({s.position, 0.0});
}

core::Vec2 BallModel::predictedPosition(std::int64_t t_ns) const {
  const core::BallEstimate s = tracker_.state();
  const double dt = std::max(0.0, seconds(t_ns - last_measurement_ns_.value_or(t_ns)));
  return s.position + s.velocity * dt;
}

void BallModel::accept(const Stamped& m) {
  last_measurement_ns_ = m.stamp_ns;
  last_confidence_ = m.confidence;
  last_measured_ = m.position;
}

void BallModel::startTrack(const std::vector<Stamped>& sequence) {
  tracker_.reset();  // a new track: nothing carried over from the old one
  bool ok = true;
  for (std::size_t i = 0; i < sequence.size() && ok; ++i) {
    if (i > 0) tracker_.predict(seconds(sequence[i].stamp_ns - sequence[i - 1].stamp_ns));
    const core::Vec2 prior = tracker_.state().position;
    tracker_.update(sequence[i].position);
    ok = i == 0 || healthy(prior, sequence[i].position);
  }
  if (!ok) {
    tracker_.reset();  // the sequence does not make a sane track: start at its latest candidate
    tracker_.update(sequence.back().position);
  }
  accept(sequence.back());
}

void BallModel::addPending(const std::vector<const WorldBallCandidate*>& outside,
                           std::int64_t stamp_ns) {
  const WorldBallCandidate* best = nullptr;
  if (!pending_.empty()) {
    const Stamped& last = pending_.back();
    const double reach = params_.gate_m + params_.max_speed * seconds(stamp_ns - last.stamp_ns);
    for (const WorldBallCandidate* c : outside) {
      if ((c->position - last.position).norm() <= reach &&
          (best == nullptr || c->confidence > best->confidence)) {
        best = c;
      }
    }
  }
  if (best == nullptr) {  // nothing continues the pending sequence: it starts anew
    pending_.clear();
    for (const WorldBallCandidate* c : outside) {
      if (best == nullptr || c->confidence > best->confidence) best = c;
    }
  }
  pending_.push_back({best->position, best->confidence, stamp_ns});
}

BallUpdate BallModel::measure(const std::vector<WorldBallCandidate>& candidates,
                              std::int64_t stamp_ns) {
  if (last_measurement_ns_ && stamp_ns < *last_measurement_ns_) return BallUpdate::kStale;
  if (!pending_.empty() && stamp_ns < pending_.back().stamp_ns) return BallUpdate::kStale;

  std::vector<const WorldBallCandidate*> usable;
  usable.reserve(candidates.size());
  for (const WorldBallCandidate& c : candidates) {
    if (plausible(c)) usable.push_back(&c);
  }
  if (usable.empty()) return BallUpdate::kNoCandidate;

  const auto most_confident = [](const std::vector<const WorldBallCandidate*>& among) {
    return *std::max_element(among.begin(), among.end(),
                             [](const WorldBallCandidate* a, const WorldBallCandidate* b) {
                               return a->confidence < b->confidence;
                             });
  };
  if (!tracking(stamp_ns)) {
    pending_.clear();
    const WorldBallCandidate* best = most_confident(usable);
    startTrack({{best->position, best->confidence, stamp_ns}});
    return BallUpdate::kUpdated;
  }

  const core::Vec2 prediction = predictedPosition(stamp_ns);
  std::vector<const WorldBallCandidate*> inside;
  std::vector<const WorldBallCandidate*> outside;
  for (const WorldBallCandidate* c : usable) {
    const bool near = (c->position - prediction).norm() <= params_.gate_m ||
                      (c->position - last_measured_).norm() <= params_.gate_m;
    (near ? inside : outside).push_back(c);
  }
  if (inside.empty()) {
    addPending(outside, stamp_ns);
    if (pending_.size() < static_cast<std::size_t>(params_.reacquire_frames)) {
      return BallUpdate::kGatedOut;
    }
    const std::vector<Stamped> sequence = std::move(pending_);
    pending_.clear();
    startTrack(sequence);
    return BallUpdate::kRestarted;
  }
  pending_.clear();

  const WorldBallCandidate* best = most_confident(inside);
  const Stamped m{best->position, best->confidence, stamp_ns};
  tracker_.predict(seconds(stamp_ns - *last_measurement_ns_));
  const core::Vec2 prior = tracker_.state().position;
  tracker_.update(m.position);
  if (!healthy(prior, m.position)) {
    startTrack({m});
    return BallUpdate::kReset;
  }
  accept(m);
  return BallUpdate::kUpdated;
}

msg::BallEstimate BallModel::estimate(std::int64_t t_ns) const {
  msg::BallEstimate out;
  out.valid(false);
  out.position(msg::Vec2{});
  out.velocity(msg::Vec2{});
  out.confidence(0.0);
  const core::BallEstimate s = tracker_.state();
  if (!tracking(t_ns) || !s.position.allFinite() || !s.velocity.allFinite()) return out;

  core::Vec2 v = s.velocity;
  const double speed = v.norm();
  if (speed > params_.max_speed) v *= params_.max_speed / speed;
  const double age = std::max(0.0, seconds(t_ns - *last_measurement_ns_));
  core::Vec2 p = s.position + v * age;
  for (int i = 0; i < 2; ++i) {
    const double bound = params_.bounds(i);
    if (p(i) > bound || p(i) < -bound) {
      p(i) = std::clamp(p(i), -bound, bound);
      if (p(i) * v(i) > 0.0) v(i) = 0.0;  // held at the wall: no motion out of the field
    }
  }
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

#include "comm_server/comm_server.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "comm_server/team_checks.hpp"

namespace omni::comm_server {
namespace {

template <class T>
Relay<T> rejected(frame::HealthStats& health, std::string_view counter, std::string reason) {
  health.count(counter);
  Relay<T> r;
  r.rejected = std::move(reason);
  return r;
}

}  // namespace

CommServer::CommServer(CommServerConfig config, frame::HealthStats& health)
    : config_(std::move(config)), health_(health), period_ns_(0) {
  if (!(config_.rate_hz > 0.0 && config_.rate_hz <= 10.0)) {
    throw std::invalid_argument("CommServer: rate_hz must be in (0, 10]");
  }
  if (config_.intent_timeout_ns <= 0) {
    throw std::invalid_argument("CommServer: intent_timeout_ns must be positive");
  }
  period_ns_ = static_cast<std::int64_t>(std::llround(1e9 / config_.rate_hz));
}

Relay<msg::TeamMateState> CommServer::onWorldModel(const msg::WorldModel& m) {
  if (auto problem = checkWorldModel(m, config_.team, config_.robot)) {
    return rejected<msg::TeamMateState>(health_, frame::kInvalidMessages, std::move(*problem));
  }
  if (last_world_stamp_ && m.stamp_ns() < *last_world_stamp_) {
    return rejected<msg::TeamMateState>(health_, frame::kDroppedMessages,
                                        "world model older than the previous one");
  }
  last_world_stamp_ = m.stamp_ns();
  Relay<msg::TeamMateState> out;
  if (last_sent_stamp_ && m.stamp_ns() - *last_sent_stamp_ < period_ns_) return out;
  last_sent_stamp_ = m.stamp_ns();

  msg::TeamMateState s;
  s.team(static_cast<std::uint8_t>(config_.team));
  s.robot(static_cast<std::uint8_t>(config_.robot));
  s.stamp_ns(m.stamp_ns());
  s.pose(m.pose().pose());
  msg::BallEstimate ball = m.ball();
  if (!ball.valid()) ball = msg::BallEstimate{};  // no stale numbers in the unused fields
  s.ball(ball);
  const bool intent_fresh =
      intent_ && m.stamp_ns() - intent_->stamp_ns() <= config_.intent_timeout_ns;
  if (intent_fresh) {
    s.role(intent_->role());
    s.intention(intent_->intention());
    s.target(intent_->target());
  } else {
    s.role(msg::ROLE_NONE);
    s.intention(msg::INTENTION_IDLE);
    msg::Vec2 here;
    here.x(m.pose().pose().x());
    here.y(m.pose().pose().y());
    s.target(here);
  }
  out.message = s;
  return out;
}

Relay<msg::TeamIntent> CommServer::onTeamIntent(const msg::TeamIntent& m) {
  if (auto problem = checkTeamIntent(m, config_.robot)) {
    return rejected<msg::TeamIntent>(health_, frame::kInvalidMessages, std::move(*problem));
  }
  if (intent_ && m.stamp_ns() < intent_->stamp_ns()) {
    return rejected<msg::TeamIntent>(health_, frame::kDroppedMessages,
                                     "intent older than the previous one");
  }
  intent_ = m;
  Relay<msg::TeamIntent> out;
  out.message = m;
  return out;
}

Relay<msg::TeamMateState> CommServer::onTeamMate(const msg::TeamMateState& m) {
  Relay<msg::TeamMateState> out;
  if (m.team() == config_.team && m.robot() == config_.robot) return out;  // own echo
  if (auto problem = checkTeamMate(m, config_.team)) {
    return rejected<msg::TeamMateState>(health_, frame::kInvalidMessages, std::move(*problem));
  }
  out.message = m;
  return out;
}

Relay<msg::RefereeState> CommServer::onRefereeState(const msg::RefereeState& m) {
  if (auto problem = checkRefereeState(m)) {
    return rejected<msg::RefereeState>(health_, frame::kInvalidMessages, std::move(*problem));
  }
  Relay<msg::RefereeState> out;
  out.message = m;
  return out;
}

void CommServer::recordTeamTx(std::uint64_t bytes, std::int64_t now_ns) {
  health_.count(kTeamTxBytes, bytes);
  if (!window_start_) window_start_ = now_ns;
  window_bytes_ += bytes;
  ++window_samples_;
}

std::optional<TxRate> CommServer::takeTxRate(std::int64_t now_ns) {
  if (!window_start_) {
    window_start_ = now_ns;
    return std::nullopt;
  }
  const std::int64_t elapsed = now_ns - *window_start_;
  if (elapsed < 1'000'000'000) return std::nullopt;
  TxRate rate;
  rate.bytes = window_bytes_;
  rate.samples = window_samples_;
  rate.bytes_per_second = static_cast<double>(window_bytes_) / (static_cast<double>(elapsed) * 1e-9);
  window_start_ = now_ns;
  window_bytes_ = 0;
  window_samples_ = 0;
  return rate;
}

}  // namespace omni::comm_server

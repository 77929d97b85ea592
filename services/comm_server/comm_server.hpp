#pragma once
// CommServer: the comm server's logic without DDS — the only bridge between a robot's domain
// and its team's domain.
//
// - Own state out: each world/model may become the robot's team/mates sample for the team
//   domain (pose, ball, and role/intention/target of the latest team/intent), at most once per
//   1/rate_hz of message time: rate-limited by the world model's stamps, so simulated time in
//   lockstep. An intent older than intent_timeout (against the world model's stamp), or none,
//   gives ROLE_NONE / INTENTION_IDLE with the target at the own position.
// - Team mates in: team/mates from the team domain go into the robot domain, except the own
//   echo (a participant's reader also gets its own writer's samples). Stale ones expire by the
//   topic's lifespan (1 s), not here.
// - Referee in: referee/state from the team domain goes into the robot domain unchanged (both
//   sides durable: a late robot process learns the current state).
// Everything received is validated; a bad message is dropped and counted (invalid_messages),
// a world model older than the previous one too (dropped_messages).
// Team traffic: recordTeamTx counts the bytes written to the team domain (team_tx_bytes), and
// takeTxRate gives the rate once per second of the service's time.

#include <cstdint>
#include <optional>
#include <string>

#include "frame/health_stats.hpp"
#include "msg/referee.h"
#include "msg/team_mate.h"
#include "msg/world_model.h"

namespace omni::comm_server {

inline constexpr const char* kTeamTxBytes = "team_tx_bytes";

struct CommServerConfig {
  int team = 0;
  int robot = 1;
  double rate_hz = 10.0;                     ///< (0, 10]
  std::int64_t intent_timeout_ns = 1'000'000'000;
};

/// A message to pass on, or why none.
template <class T>
struct Relay {
  std::optional<T> message;
  std::optional<std::string> rejected;  ///< set when the input was dropped as bad
};

/// Team traffic over one window.
struct TxRate {
  double bytes_per_second = 0.0;
  std::uint64_t bytes = 0;
  std::uint64_t samples = 0;
};

class CommServer {
 public:
  /// Throws std::invalid_argument for a rate outside (0, 10] Hz or a non-positive timeout.
  /// `health` must outlive the server.
  CommServer(CommServerConfig config, frame::HealthStats& health);

  /// The own world model; the team/mates sample for the team domain when one is due.
  Relay<msg::TeamMateState> onWorldModel(const msg::WorldModel& m);
  /// The own tactics' intent; remembered for the next samples.
  Relay<msg::TeamIntent> onTeamIntent(const msg::TeamIntent& m);
  /// A team/mates sample from the team domain; the sample for the robot domain unless it is
  /// the own echo or bad.
  Relay<msg::TeamMateState> onTeamMate(const msg::TeamMateState& m);
  /// The referee state from the team domain; the sample for the robot domain unless bad.
  Relay<msg::RefereeState> onRefereeState(const msg::RefereeState& m);

  /// Counts `bytes` written to the team domain at `now_ns`.
  void recordTeamTx(std::uint64_t bytes, std::int64_t now_ns);
  /// The traffic since the last rate, once at least a second of `now_ns` has passed.
  std::optional<TxRate> takeTxRate(std::int64_t now_ns);

  std::int64_t periodNs() const { return period_ns_; }
  const CommServerConfig& config() const { return config_; }

 private:
  CommServerConfig config_;
  frame::HealthStats& health_;
  std::int64_t period_ns_;
  std::optional<std::int64_t> last_world_stamp_;
  std::optional<std::int64_t> last_sent_stamp_;
  std::optional<msg::TeamIntent> intent_;
  std::optional<std::int64_t> window_start_;
  std::uint64_t window_bytes_ = 0;
  std::uint64_t window_samples_ = 0;
};

}  // namespace omni::comm_server

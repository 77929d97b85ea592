#pragma once
// The team's worldstate for the RefBox (refbox/MSLWMD-schema.json), built from the team mates'
// shared states (team/mates on the team domain):
//   {"type": "worldstate", "teamName", "intention", "ageMs" (integer), "robots": [{"id",
//    "pose": [x, y, θ], "targetPose": [x, y, θ], "velocity": [vx, vy, ω], "intention",
//    "ballEngaged": 0|1}], "balls": [{"position": [x, y, z], "velocity": [3], "confidence"}],
//    "obstacles": []}
// Units m, m/s, rad, world frame. What the mates do not carry:
// - targetPose's heading is the robot's current heading (team/mates has a target point only);
// - velocity is the difference of the robot's last two poses over their stamps (0 for the first
//   sample or a gap over a second);
// - ballEngaged is 1 while the robot dribbles, passes or shoots (its intention);
// - batteryLevel is left out (team/mates carries no battery; the schema requires no robot key);
// - obstacles stay empty (team/mates carries none);
// - balls: the valid ball estimate with the highest confidence among the mates, z = 0;
// - the team's intention is that of its attacker, else of the lowest robot number, else idle.
// ageMs is the time since the newest mate sample arrived (0 without mates). Mates whose latest
// sample arrived longer ago than the topic's lifespan (team/mates: 1 s) are dropped, as DDS
// drops them from a reader's history. Time is the caller's (wall) clock in ns; the RefBox is a
// real-time peer.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "msg/team_mate.h"

namespace omni::referee_bridge {

class WorldstateBuilder {
 public:
  /// `team_slot` 0 or 1: mates of another team are refused; `lifespan_ns` > 0.
  /// Throws std::invalid_argument otherwise.
  WorldstateBuilder(std::string team_name, int team_slot, std::int64_t lifespan_ns);

  /// Keeps one team mate sample that arrived at `received_ns`. Returns why it was refused
  /// (wrong team or robot, non-finite or absurd values), nothing when it was kept.
  std::optional<std::string> onTeamMate(const msg::TeamMateState& mate, std::int64_t received_ns);

  /// The worldstate at `now_ns` (expired mates are forgotten first).
  nlohmann::json build(std::int64_t now_ns);
  /// build() as compact JSON text, without the NUL terminator.
  std::string text(std::int64_t now_ns);

  /// Mates held (before expiry at the next build).
  std::size_t mates() const noexcept { return mates_.size(); }

 private:
  struct Mate {
    msg::TeamMateState state;
    std::int64_t received_ns = 0;
    double vx = 0.0, vy = 0.0, omega = 0.0;
  };

  std::string team_name_;
  int team_slot_;
  std::int64_t lifespan_ns_;
  std::map<int, Mate> mates_;  // by robot number
};

/// "idle", "move", "dribble", "pass", "shoot", "receive", "block".
std::string intentionName(msg::Intention intention);

}  // namespace omni::referee_bridge

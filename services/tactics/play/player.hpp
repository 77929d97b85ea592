#pragma once
// Player: tactics' play mode for one robot. world/model (+ referee/state, team/mates) →
// robot/drive + team/intent, composed of
//   GameStateMachine (referee → play state), RoleAssigner (roles from the shared team data),
//   set-piece placements, Goalkeeper, Attacker / supporter / defender, Navigator (grid
//   planner), Dribbler (ch. 7.3) and Motion (bounded, wheel-limited commands).
//
// Inputs. updateReferee() and updateMate() take the referee state and the team mates' states
// as they arrive; step() answers one world model (the camera paces the cycle, as in path
// mode). Each input is validated (input_checks.hpp): a bad one is dropped, counted
// (frame::kInvalidMessages) and changes nothing; a world model not newer than the previous
// one is dropped and counted the same way; a mate's state older than the one held for it is
// dropped as stale (frame::kDroppedMessages). Mates whose newest state is older than
// mate_timeout against the world model's stamp count as gone. The ball is the own estimate
// while its confidence is at least kTrustedBallConfidence, else the team's most confident
// (teamBall), so a far, flickering own estimate does not steer the goalkeeper. An implausible
// estimate (beyond kBallBeyondField outside the lines, faster than kMaxBallSpeed) counts as
// none. Without any referee state yet
// the robot is STOPPED (as while the bridge is not connected).
//
// Per world model:
//  - the own robot red-carded or in repair (referee penalties) → brake to a standstill;
//  - STOPPED → brake to a standstill (stop decelerations: within 1 s of stamps);
//  - PARK → its park position; PREPARE → its set-piece placement;
//  - PLAYING → the role's behaviour; while an opponent restart is pending, the set-piece
//    placement (keep the distance); while an own restart is pending, the attacker passes if
//    a team mate stands free. A pending restart is over when the ball has been seen more than
//    kRestartMove from where it was at START for kRestartMoveCycles cycles in a row, the own
//    robot kicked it, or restart_wait passed.
//  - Output: DriveCommand stamped with the world model's stamp, seq +1, robot-frame command
//    within the wheel limit (Motion's guard; a replaced command counts "unsafe_commands"),
//    kick_strength 0 or 1..128; TeamIntent (role, intention, target) at most every
//    intent_period.
// Time is the world models' stamps; the class reads no clock.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "frame/health_stats.hpp"
#include "msg/drive_command.h"
#include "msg/referee.h"
#include "msg/team_mate.h"
#include "msg/world_model.h"
#include "tactics/play/field_player.hpp"
#include "tactics/play/game_state.hpp"
#include "tactics/play/goalkeeper.hpp"
#include "tactics/play/motion.hpp"
#include "tactics/play/navigator.hpp"
#include "tactics/play/role_assigner.hpp"

namespace omni::tactics::play {

inline constexpr double kRestartMove = 0.5;  ///< [m] the ball is in play after moving this far
/// ... seen that far for this many cycles in a row (a jump of the estimate is no kick).
inline constexpr int kRestartMoveCycles = 10;
/// A ball estimate farther than this beyond the outer lines, or faster than kMaxBallSpeed,
/// is implausible and taken as no estimate (a diverging tracker).
inline constexpr double kBallBeyondField = 1.5;  ///< [m] (the wall stands 1 m out)
inline constexpr double kMaxBallSpeed = 15.0;    ///< [m/s] (the strongest kick: 10 m/s)
/// The own ball estimate is used below this confidence only when no team mate is surer.
inline constexpr double kTrustedBallConfidence = 0.2;

struct PlayerOutput {
  std::optional<msg::DriveCommand> drive;
  std::optional<msg::TeamIntent> intent;
  std::vector<std::string> rejected;  ///< why inputs were dropped (for the log)
};

class Player {
 public:
  /// Throws std::invalid_argument for invalid params. `health` must outlive the player.
  Player(PlayParams params, frame::HealthStats& health);

  /// A referee state; the reason when it was dropped.
  std::optional<std::string> updateReferee(const msg::RefereeState& state);
  /// A team mate's state; the reason when it was dropped.
  std::optional<std::string> updateMate(const msg::TeamMateState& mate);

  /// One cycle for a world model.
  PlayerOutput step(const msg::WorldModel& world);
  /// The referee and team mate states received since the last cycle, then the cycle.
  PlayerOutput step(const msg::WorldModel& world, std::span<const msg::RefereeState> referee,
                    std::span<const msg::TeamMateState> mates);

  const PlayState& playState() const { return game_.state(); }
  msg::Role role() const { return roles_.roleOf(params_.robot); }
  const Assignment& assignment() const { return roles_.current(); }
  const Goalkeeper& goalkeeper() const { return goalkeeper_; }
  const Attacker& attacker() const { return attacker_; }
  const PlayParams& params() const { return params_; }

 private:
  Situation situation(const msg::WorldModel& world);
  void assignRoles(const Situation& s);
  BehaviourOutput behave(const Situation& s);
  BehaviourOutput place(const Situation& s, SetPiece piece, bool ours);
  BehaviourOutput standStill(const Situation& s) const;
  void trackRestart(const Situation& s, bool kicked);
  bool selfPenalized() const;
  std::optional<Vec2> attackerPosition(const Situation& s) const;

  PlayParams params_;
  frame::HealthStats& health_;
  Side side_;
  GameStateMachine game_;
  RoleAssigner roles_;
  Motion motion_;
  Navigator navigator_;
  Goalkeeper goalkeeper_;
  Attacker attacker_;
  std::optional<msg::RefereeState> referee_;
  std::map<int, msg::TeamMateState> mates_;
  bool started_ = false;
  std::int64_t last_stamp_ns_ = 0;
  core::Pose2 last_pose_{};
  std::uint32_t seq_ = 0;
  std::optional<std::int64_t> last_intent_ns_;
  bool state_changed_ = false;
  std::optional<std::int64_t> restart_since_ns_;
  std::optional<Vec2> restart_ball_;
  int restart_moved_cycles_ = 0;
};

}  // namespace omni::tactics::play

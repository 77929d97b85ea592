#pragma once
// The whole game state as the referee box set it, kept from its one-shot commands, so that the
// bridge can publish it as durable state (a robot that starts late is in sync at once). Plain
// data and logic, no DDS (referee_state.hpp turns it into msg::RefereeState); standard library
// only (fuzzed).
//
// Rules (services/referee_bridge/README.md has them as the contract for tactics):
// - Every accepted command except WELCOME becomes last_command with its target slot and robot
//   id, increments command_counter and sets stamp_ns.
// - WELCOME sets the own team id (the configured one is used until then) and nothing else.
// - targetTeam equal to the own id is the own slot, any other id the other slot.
// - Stage: FIRST_HALF, SECOND_HALF, FIRST/SECOND_HALF_OVERTIME start their halves; HALF_TIME is
//   the half-time break (of the overtime after an overtime half); END_GAME ends the game, or
//   after the second overtime half starts the penalty shoot-out; GAMEOVER ends it.
// - set_piece_owner: the team of the last KICKOFF, FREEKICK, GOALKICK, THROWIN, CORNER or
//   PENALTY; kept through START (the taker of the restart stays known) and through the
//   information commands (cards, repairs, goals, substitutions, stage starts); cleared by STOP,
//   DROP_BALL, PARK, HALF_TIME, END_GAME, GAMEOVER and RESET. set_piece is that command, kept
//   and cleared with it (a robot that starts during the restart learns what is being taken).
// - GOAL +1 (at most 255), SUBGOAL −1 (never below 0) for the target team.
// - Cards and repairs per (team, robot id); robot id 0 when the message names none. At most
//   kMaxPenalties entries; a new robot beyond that is not recorded (counted).
// - RESET: stage, score, set piece and penalties back to the start; the counter keeps counting.
// - (Re)connect: last_command STOP without target, connected; disconnect: the same but not
//   connected. Neither counts as a command; the rest of the state (score, stage) is kept.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "referee_bridge/refbox_command.hpp"

namespace omni::referee_bridge {

enum class Stage : std::uint8_t {
  PreGame,
  FirstHalf,
  HalfTime,
  SecondHalf,
  OvertimeBreak,
  OvertimeFirstHalf,
  OvertimeHalfTime,
  OvertimeSecondHalf,
  PenaltyShootout,
  PostGame,
};

inline constexpr std::uint8_t kNoTeam = 255;
inline constexpr std::size_t kMaxPenalties = 64;

struct RobotPenalty {
  std::uint8_t team = 0;   ///< slot
  std::uint8_t robot = 0;  ///< RefBox robotID 1..99, 0 when not named
  std::uint8_t yellow_cards = 0;
  bool red_card = false;
  bool in_repair = false;

  bool operator==(const RobotPenalty&) const = default;
};

struct GameState {
  std::int64_t stamp_ns = 0;
  Stage stage = Stage::PreGame;
  /// STOP until the first command (a bridge that just started is not connected yet).
  Command last_command = Command::Stop;
  std::uint8_t command_target_team = kNoTeam;
  std::array<std::uint8_t, 2> score{0, 0};
  std::uint8_t set_piece_owner = kNoTeam;
  std::optional<Command> set_piece;  ///< the set piece set_piece_owner takes
  std::uint32_t command_counter = 0;
  std::uint8_t command_robot = 0;
  bool connected = false;
  std::vector<RobotPenalty> penalties;

  bool operator==(const GameState&) const = default;
};

/// What applying one message did.
enum class Applied : std::uint8_t {
  Changed,   ///< the game state changed: publish it
  OwnIdSet,  ///< WELCOME: the own team id changed (or was confirmed); state unchanged
  NoTarget,  ///< a team command without a resolvable team (legacy 'W'): nothing changed
};

class GameStateKeeper {
 public:
  /// `own_slot` 0 or 1 (std::invalid_argument otherwise); `configured_id` the team id used
  /// until a WELCOME names the team (e.g. "224.16.32.127").
  GameStateKeeper(int own_slot, std::string configured_id);

  /// Applies one decoded message that arrived at `now_ns`.
  Applied apply(const RefboxMessage& message, std::int64_t now_ns);
  /// A new connection to the box: STOP, connected.
  void onConnected(std::int64_t now_ns);
  /// The connection is gone: STOP, not connected.
  void onDisconnected(std::int64_t now_ns);

  const GameState& state() const noexcept { return state_; }
  const std::string& ownTeamId() const noexcept { return own_id_; }
  int ownSlot() const noexcept { return own_slot_; }
  /// Cards or repairs not recorded because the table was full.
  std::uint64_t penaltiesDropped() const noexcept { return penalties_dropped_; }

  /// The slot a targetTeam names: own id → own slot, other non-empty → other slot, "" → none.
  std::uint8_t slotOf(const std::string& target_team) const;

 private:
  void safeStop(std::int64_t now_ns, bool connected);
  void updateStage(Command command);
  void updateScoreAndPenalties(Command command, std::uint8_t slot, int robot);
  RobotPenalty* penalty(std::uint8_t slot, int robot);

  int own_slot_;
  std::string own_id_;
  GameState state_;
  std::uint64_t penalties_dropped_ = 0;
};

}  // namespace omni::referee_bridge

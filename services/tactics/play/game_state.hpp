#pragma once
// GameStateMachine: referee/state (as the referee bridge keeps it) → the play state the
// behaviours act on.
//
//   connected == false, STOP, NONE, RESET, the end of a part (END_PART, HALF_TIME,
//   END_GAME, GAME_OVER)                       → STOPPED: stand still within 1 s
//   PARK                                       → PARK: drive to the park position and stop
//   KICKOFF, FREEKICK, GOALKICK, THROWIN,
//   CORNER, PENALTY                            → PREPARE(piece, ours = target is the own slot;
//                                                without a target, set_piece_owner decides)
//   DROP_BALL                                  → PREPARE(drop ball)
//   START                                      → PLAYING; after a PREPARE the set piece is a
//                                                pending restart (ours: the taker kicks it;
//                                                theirs: keep the distance) until restartTaken();
//                                                without a PREPARE (started late) the state's
//                                                set_piece and set_piece_owner name it
//   GOAL, SUBGOAL, cards, REPAIR(_END),
//   SUBSTITUTION, IS_ALIVE, WELCOME, and the
//   start of a half (FIRST_HALF, SECOND_HALF,
//   *_HALF_OVERTIME)                           → no change (information only: a half starts
//                                                with its KICKOFF, which may come first)
// A state is taken once per (command_counter, connected, last_command): the bridge
// republishing the same state does not restart a set piece. The class does not validate
// (Player does) and reads no clock.

#include <cstdint>
#include <optional>

#include "msg/referee.h"

namespace omni::tactics::play {

enum class Phase { kStopped, kPark, kPrepare, kPlaying };

enum class SetPiece { kNone, kKickOff, kFreeKick, kGoalKick, kThrowIn, kCorner, kPenalty, kDropBall };

const char* toString(Phase phase);
const char* toString(SetPiece piece);

struct PlayState {
  Phase phase = Phase::kStopped;
  /// PREPARE: the set piece being prepared; PLAYING: the pending restart (kNone once taken).
  SetPiece piece = SetPiece::kNone;
  bool ours = false;  ///< the own team takes `piece`
  bool operator==(const PlayState&) const = default;
};

class GameStateMachine {
 public:
  explicit GameStateMachine(int team);

  /// Takes a (validated) referee state; returns true when the play state changed.
  bool update(const msg::RefereeState& state);
  /// The pending restart has been taken (or waited for): normal play from now.
  void restartTaken();

  const PlayState& state() const { return state_; }

 private:
  struct Key {
    std::uint32_t counter;
    bool connected;
    int command;
    bool operator==(const Key&) const = default;
  };

  int team_;
  PlayState state_{};
  std::optional<Key> last_;
};

/// The set piece a command announces, kNone for every other command.
SetPiece setPieceOf(msg::RefereeCommand command);

/// True when the referee has sent `robot` of `team` off (red card) or into repair: it must
/// stand still.
bool penalized(const msg::RefereeState& state, int team, int robot);

}  // namespace omni::tactics::play

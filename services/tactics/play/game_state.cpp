#include "tactics/play/game_state.hpp"

namespace omni::tactics::play {

const char* toString(Phase phase) {
  switch (phase) {
    case Phase::kStopped: return "stopped";
    case Phase::kPark: return "park";
    case Phase::kPrepare: return "prepare";
    case Phase::kPlaying: return "playing";
  }
  return "?";
}

const char* toString(SetPiece piece) {
  switch (piece) {
    case SetPiece::kNone: return "none";
    case SetPiece::kKickOff: return "kickoff";
    case SetPiece::kFreeKick: return "freekick";
    case SetPiece::kGoalKick: return "goalkick";
    case SetPiece::kThrowIn: return "throwin";
    case SetPiece::kCorner: return "corner";
    case SetPiece::kPenalty: return "penalty";
    case SetPiece::kDropBall: return "dropball";
  }
  return "?";
}

SetPiece setPieceOf(msg::RefereeCommand command) {
  switch (command) {
    case msg::COMMAND_KICKOFF: return SetPiece::kKickOff;
    case msg::COMMAND_FREEKICK: return SetPiece::kFreeKick;
    case msg::COMMAND_GOALKICK: return SetPiece::kGoalKick;
    case msg::COMMAND_THROWIN: return SetPiece::kThrowIn;
    case msg::COMMAND_CORNER: return SetPiece::kCorner;
    case msg::COMMAND_PENALTY: return SetPiece::kPenalty;
    case msg::COMMAND_DROP_BALL: return SetPiece::kDropBall;
    default: return SetPiece::kNone;
  }
}

GameStateMachine::GameStateMachine(int team) : team_(team) {}

bool GameStateMachine::update(const msg::RefereeState& s) {
  const Key key{s.command_counter(), s.connected(), static_cast<int>(s.last_command())};
  if (last_ && *last_ == key) return false;
  last_ = key;
  const PlayState before = state_;
  if (!s.connected()) {
    state_ = {};
    return state_ != before;
  }
  const msg::RefereeCommand command = s.last_command();
  switch (command) {
    case msg::COMMAND_PARK:
      state_ = {Phase::kPark, SetPiece::kNone, false};
      break;
    case msg::COMMAND_START:
      if (state_.phase == Phase::kPrepare) {
        state_.phase = Phase::kPlaying;
        if (state_.piece == SetPiece::kDropBall) state_ = {Phase::kPlaying, SetPiece::kNone, false};
      } else if (state_.phase != Phase::kPlaying) {
        // No PREPARE seen (a tactics that started during the restart): the bridge's set_piece
        // tells what is being taken.
        const SetPiece pending = setPieceOf(s.set_piece());
        const bool restart = pending != SetPiece::kNone && pending != SetPiece::kDropBall;
        state_ = {Phase::kPlaying, restart ? pending : SetPiece::kNone,
                  restart && s.set_piece_owner() == team_};
      }
      break;
    case msg::COMMAND_KICKOFF:
    case msg::COMMAND_FREEKICK:
    case msg::COMMAND_GOALKICK:
    case msg::COMMAND_THROWIN:
    case msg::COMMAND_CORNER:
    case msg::COMMAND_PENALTY:
    case msg::COMMAND_DROP_BALL: {
      const SetPiece piece = setPieceOf(command);
      std::uint8_t owner = s.command_target_team();
      if (owner == msg::NO_TEAM) owner = s.set_piece_owner();
      const bool ours = piece != SetPiece::kDropBall && owner == team_;
      state_ = {Phase::kPrepare, piece, ours};
      break;
    }
    case msg::COMMAND_GOAL:
    case msg::COMMAND_SUBGOAL:
    case msg::COMMAND_YELLOW_CARD:
    case msg::COMMAND_RED_CARD:
    case msg::COMMAND_DOUBLE_YELLOW:
    case msg::COMMAND_REPAIR:
    case msg::COMMAND_REPAIR_END:
    case msg::COMMAND_SUBSTITUTION:
    case msg::COMMAND_IS_ALIVE:
    case msg::COMMAND_WELCOME:
    case msg::COMMAND_FIRST_HALF:
    case msg::COMMAND_SECOND_HALF:
    case msg::COMMAND_FIRST_HALF_OVERTIME:
    case msg::COMMAND_SECOND_HALF_OVERTIME:
      break;  // information: the game goes on as it was (a half begins with its kick-off)
    default:  // STOP, NONE, RESET, END_PART, HALF_TIME, END_GAME, GAME_OVER
      state_ = {};
      break;
  }
  return state_ != before;
}

void GameStateMachine::restartTaken() {
  if (state_.phase == Phase::kPlaying) state_ = {Phase::kPlaying, SetPiece::kNone, false};
}

bool penalized(const msg::RefereeState& state, int team, int robot) {
  for (const msg::RobotPenalty& p : state.penalties()) {
    if (p.team() == team && p.robot() == robot && (p.red_card() || p.in_repair())) return true;
  }
  return false;
}

}  // namespace omni::tactics::play

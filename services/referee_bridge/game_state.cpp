#include "referee_bridge/game_state.hpp"

#include <stdexcept>
#include <utility>

namespace omni::referee_bridge {
namespace {

bool isSetPiece(Command c) {
  return c == Command::Kickoff || c == Command::Freekick || c == Command::Goalkick ||
         c == Command::Throwin || c == Command::Corner || c == Command::Penalty;
}

bool clearsSetPiece(Command c) {
  return c == Command::Stop || c == Command::DropBall || c == Command::Park ||
         c == Command::HalfTime || c == Command::EndGame || c == Command::GameOver ||
         c == Command::Reset;
}

}  // namespace

GameStateKeeper::GameStateKeeper(int own_slot, std::string configured_id)
    : own_slot_(own_slot), own_id_(std::move(configured_id)) {
  if (own_slot != 0 && own_slot != 1) {
    throw std::invalid_argument("GameStateKeeper: own slot must be 0 or 1");
  }
}

std::uint8_t GameStateKeeper::slotOf(const std::string& target_team) const {
  if (target_team.empty()) return kNoTeam;
  return static_cast<std::uint8_t>(target_team == own_id_ ? own_slot_ : 1 - own_slot_);
}

Applied GameStateKeeper::apply(const RefboxMessage& message, std::int64_t now_ns) {
  const Command command = message.command;
  if (command == Command::Welcome) {
    if (message.target_team.empty()) return Applied::NoTarget;
    own_id_ = message.target_team;
    return Applied::OwnIdSet;
  }
  std::uint8_t slot = kNoTeam;
  if (isTeamCommand(command)) {
    if (message.target_slot) {
      if (*message.target_slot != 0 && *message.target_slot != 1) return Applied::NoTarget;
      slot = static_cast<std::uint8_t>(*message.target_slot);
    } else {
      slot = slotOf(message.target_team);
    }
    if (slot == kNoTeam) return Applied::NoTarget;
  }
  const int robot =
      message.robot_id >= kMinRobotId && message.robot_id <= kMaxRobotId ? message.robot_id : 0;

  if (command == Command::Reset) {
    const std::uint32_t counter = state_.command_counter;
    const bool connected = state_.connected;
    state_ = GameState{};
    state_.command_counter = counter;
    state_.connected = connected;
  }
  updateStage(command);
  updateScoreAndPenalties(command, slot, robot);
  if (isSetPiece(command)) {
    state_.set_piece_owner = slot;
    state_.set_piece = command;
  } else if (clearsSetPiece(command)) {
    state_.set_piece_owner = kNoTeam;
    state_.set_piece.reset();
  }
  state_.last_command = command;
  state_.command_target_team = slot;
  state_.command_robot = static_cast<std::uint8_t>(robot);
  state_.command_counter += 1;
  state_.stamp_ns = now_ns;
  return Applied::Changed;
}

void GameStateKeeper::updateStage(Command command) {
  switch (command) {
    case Command::FirstHalf:
      state_.stage = Stage::FirstHalf;
      break;
    case Command::SecondHalf:
      state_.stage = Stage::SecondHalf;
      break;
    case Command::FirstHalfOvertime:
      state_.stage = Stage::OvertimeFirstHalf;
      break;
    case Command::SecondHalfOvertime:
      state_.stage = Stage::OvertimeSecondHalf;
      break;
    case Command::HalfTime:
      state_.stage =
          state_.stage == Stage::OvertimeFirstHalf ? Stage::OvertimeHalfTime : Stage::HalfTime;
      break;
    case Command::EndGame:
      state_.stage =
          state_.stage == Stage::OvertimeSecondHalf ? Stage::PenaltyShootout : Stage::PostGame;
      break;
    case Command::GameOver:
      state_.stage = Stage::PostGame;
      break;
    default:
      break;
  }
}

RobotPenalty* GameStateKeeper::penalty(std::uint8_t slot, int robot) {
  for (RobotPenalty& p : state_.penalties) {
    if (p.team == slot && p.robot == robot) return &p;
  }
  if (state_.penalties.size() >= kMaxPenalties) {
    ++penalties_dropped_;
    return nullptr;
  }
  RobotPenalty fresh;
  fresh.team = slot;
  fresh.robot = static_cast<std::uint8_t>(robot);
  state_.penalties.push_back(fresh);
  return &state_.penalties.back();
}

void GameStateKeeper::updateScoreAndPenalties(Command command, std::uint8_t slot, int robot) {
  switch (command) {
    case Command::Goal:
      if (state_.score[slot] < 255) ++state_.score[slot];
      return;
    case Command::Subgoal:
      if (state_.score[slot] > 0) --state_.score[slot];
      return;
    case Command::YellowCard:
      if (RobotPenalty* p = penalty(slot, robot); p && p->yellow_cards < 255) ++p->yellow_cards;
      return;
    case Command::DoubleYellow:
      if (RobotPenalty* p = penalty(slot, robot); p && p->yellow_cards < 2) p->yellow_cards = 2;
      return;
    case Command::RedCard:
      if (RobotPenalty* p = penalty(slot, robot)) p->red_card = true;
      return;
    case Command::Repair:
      if (RobotPenalty* p = penalty(slot, robot)) p->in_repair = true;
      return;
    case Command::RepairEnd:
      if (RobotPenalty* p = penalty(slot, robot)) p->in_repair = false;
      return;
    default:
      return;
  }
}

void GameStateKeeper::safeStop(std::int64_t now_ns, bool connected) {
  state_.last_command = Command::Stop;
  state_.command_target_team = kNoTeam;
  state_.command_robot = 0;
  state_.set_piece_owner = kNoTeam;
  state_.set_piece.reset();
  state_.connected = connected;
  state_.stamp_ns = now_ns;
}

void GameStateKeeper::onConnected(std::int64_t now_ns) { safeStop(now_ns, true); }

void GameStateKeeper::onDisconnected(std::int64_t now_ns) { safeStop(now_ns, false); }

}  // namespace omni::referee_bridge

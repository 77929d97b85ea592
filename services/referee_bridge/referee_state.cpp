#include "referee_bridge/referee_state.hpp"

#include <vector>

namespace omni::referee_bridge {

msg::RefereeCommand toMessageCommand(Command command) {
  switch (command) {
    case Command::Start:
      return msg::COMMAND_START;
    case Command::Stop:
      return msg::COMMAND_STOP;
    case Command::DropBall:
      return msg::COMMAND_DROP_BALL;
    case Command::Park:
      return msg::COMMAND_PARK;
    case Command::FirstHalf:
      return msg::COMMAND_FIRST_HALF;
    case Command::SecondHalf:
      return msg::COMMAND_SECOND_HALF;
    case Command::FirstHalfOvertime:
      return msg::COMMAND_FIRST_HALF_OVERTIME;
    case Command::SecondHalfOvertime:
      return msg::COMMAND_SECOND_HALF_OVERTIME;
    case Command::HalfTime:
      return msg::COMMAND_HALF_TIME;
    case Command::EndGame:
      return msg::COMMAND_END_GAME;
    case Command::GameOver:
      return msg::COMMAND_GAME_OVER;
    case Command::Reset:
      return msg::COMMAND_RESET;
    case Command::Welcome:
      return msg::COMMAND_WELCOME;
    case Command::Kickoff:
      return msg::COMMAND_KICKOFF;
    case Command::Freekick:
      return msg::COMMAND_FREEKICK;
    case Command::Goalkick:
      return msg::COMMAND_GOALKICK;
    case Command::Throwin:
      return msg::COMMAND_THROWIN;
    case Command::Corner:
      return msg::COMMAND_CORNER;
    case Command::Penalty:
      return msg::COMMAND_PENALTY;
    case Command::Goal:
      return msg::COMMAND_GOAL;
    case Command::Subgoal:
      return msg::COMMAND_SUBGOAL;
    case Command::Repair:
      return msg::COMMAND_REPAIR;
    case Command::RepairEnd:
      return msg::COMMAND_REPAIR_END;
    case Command::YellowCard:
      return msg::COMMAND_YELLOW_CARD;
    case Command::DoubleYellow:
      return msg::COMMAND_DOUBLE_YELLOW;
    case Command::RedCard:
      return msg::COMMAND_RED_CARD;
    case Command::Substitution:
      return msg::COMMAND_SUBSTITUTION;
    case Command::IsAlive:
      return msg::COMMAND_IS_ALIVE;
  }
  return msg::COMMAND_STOP;
}

msg::RefereeStage toMessageStage(Stage stage) {
  switch (stage) {
    case Stage::PreGame:
      return msg::STAGE_PRE_GAME;
    case Stage::FirstHalf:
      return msg::STAGE_FIRST_HALF;
    case Stage::HalfTime:
      return msg::STAGE_HALF_TIME;
    case Stage::SecondHalf:
      return msg::STAGE_SECOND_HALF;
    case Stage::OvertimeBreak:
      return msg::STAGE_OVERTIME_BREAK;
    case Stage::OvertimeFirstHalf:
      return msg::STAGE_OVERTIME_FIRST_HALF;
    case Stage::OvertimeHalfTime:
      return msg::STAGE_OVERTIME_HALF_TIME;
    case Stage::OvertimeSecondHalf:
      return msg::STAGE_OVERTIME_SECOND_HALF;
    case Stage::PenaltyShootout:
      return msg::STAGE_PENALTY_SHOOTOUT;
    case Stage::PostGame:
      return msg::STAGE_POST_GAME;
  }
  return msg::STAGE_PRE_GAME;
}

msg::RefereeState toRefereeState(const GameState& state) {
  msg::RefereeState m;
  m.stamp_ns(state.stamp_ns);
  m.stage(toMessageStage(state.stage));
  m.last_command(toMessageCommand(state.last_command));
  m.command_target_team(state.command_target_team);
  m.score(state.score);
  m.set_piece_owner(state.set_piece_owner);
  m.set_piece(state.set_piece ? toMessageCommand(*state.set_piece) : msg::COMMAND_NONE);
  m.command_counter(state.command_counter);
  m.command_robot(state.command_robot);
  m.connected(state.connected);
  std::vector<msg::RobotPenalty> penalties;
  penalties.reserve(state.penalties.size());
  for (const RobotPenalty& p : state.penalties) {
    msg::RobotPenalty out;
    out.team(p.team);
    out.robot(p.robot);
    out.yellow_cards(p.yellow_cards);
    out.red_card(p.red_card);
    out.in_repair(p.in_repair);
    penalties.push_back(out);
  }
  m.penalties(std::move(penalties));
  return m;
}

}  // namespace omni::referee_bridge

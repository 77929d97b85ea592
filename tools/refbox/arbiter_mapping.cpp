#include "arbiter_mapping.hpp"

#include "refbox_commands.hpp"

namespace omni::refbox {

std::optional<std::string_view> refboxCommandName(msg::RefereeCommand command) {
  switch (command) {
    case msg::COMMAND_NONE:
      return "";
    case msg::COMMAND_STOP:
      return "STOP";
    case msg::COMMAND_START:
      return "START";
    case msg::COMMAND_DROP_BALL:
      return "DROP_BALL";
    case msg::COMMAND_KICKOFF:
      return "KICKOFF";
    case msg::COMMAND_FREEKICK:
      return "FREEKICK";
    case msg::COMMAND_GOALKICK:
      return "GOALKICK";
    case msg::COMMAND_THROWIN:
      return "THROWIN";
    case msg::COMMAND_CORNER:
      return "CORNER";
    case msg::COMMAND_PENALTY:
      return "PENALTY";
    case msg::COMMAND_GOAL:
      return "GOAL";
    case msg::COMMAND_PARK:
      return "PARK";
    case msg::COMMAND_RESET:
      return "RESET";
    case msg::COMMAND_END_PART:
      return "END_PART";
    case msg::COMMAND_REPAIR:
      return "REPAIR";
    case msg::COMMAND_YELLOW_CARD:
      return "YELLOW_CARD";
    case msg::COMMAND_RED_CARD:
      return "RED_CARD";
    case msg::COMMAND_SUBSTITUTION:
      return "SUBSTITUTION";
    case msg::COMMAND_SUBGOAL:
      return "SUBGOAL";
    case msg::COMMAND_REPAIR_END:
      return "REPAIR_END";
    case msg::COMMAND_DOUBLE_YELLOW:
      return "DOUBLE_YELLOW";
    case msg::COMMAND_IS_ALIVE:
      return "IS_ALIVE";
    case msg::COMMAND_FIRST_HALF:
      return "FIRST_HALF";
    case msg::COMMAND_SECOND_HALF:
      return "SECOND_HALF";
    case msg::COMMAND_FIRST_HALF_OVERTIME:
      return "FIRST_HALF_OVERTIME";
    case msg::COMMAND_SECOND_HALF_OVERTIME:
      return "SECOND_HALF_OVERTIME";
    case msg::COMMAND_HALF_TIME:
      return "HALF_TIME";
    case msg::COMMAND_END_GAME:
      return "END_GAME";
    case msg::COMMAND_GAME_OVER:
      return "GAMEOVER";
    case msg::COMMAND_WELCOME:
      return std::nullopt;
  }
  return std::nullopt;
}

ArbiterCallMapper::Result ArbiterCallMapper::map(const msg::ArbiterCall& call) {
  Result result;
  if (last_seq_ && call.seq() <= *last_seq_) {
    result.outcome = Outcome::Duplicate;
    result.reason = "seq " + std::to_string(call.seq()) + " already taken (last " +
                    std::to_string(*last_seq_) + ")";
    return result;
  }
  last_seq_ = call.seq();
  auto invalid = [&](std::string why) {
    result.outcome = Outcome::Invalid;
    result.reason = "arbiter call seq " + std::to_string(call.seq()) + ": " + std::move(why);
    return result;
  };
  std::optional<std::string_view> name = refboxCommandName(call.command());
  if (call.command() == msg::COMMAND_END_PART) {
    name = in_second_half_ ? "END_GAME" : "HALF_TIME";
  }
  if (!name) {
    return invalid("command " + std::to_string(static_cast<int>(call.command())) +
                   " is not sent by the box on request");
  }
  const std::optional<CommandInfo> info = findCommand(*name);
  if (!info) {
    return invalid("command \"" + std::string(*name) + "\" is not in the table");
  }
  const int slot = call.target_team();
  if (slot != 0 && slot != 1 && slot != msg::NO_TEAM) {
    return invalid("target team " + std::to_string(slot) + " is not 0, 1 or NO_TEAM");
  }
  const int robot = call.robot();
  if (robot > kMaxRobotId) {
    return invalid("robot " + std::to_string(robot) + " is above 99");
  }
  CommandRequest request;
  request.command = std::string(*name);
  if (info->team) {
    if (slot == msg::NO_TEAM) {
      return invalid("\"" + request.command + "\" needs a team");
    }
    request.target = TargetRef::onSide(slot);
  }
  if (robot != 0) {
    if (info->robot == RobotId::None) {
      return invalid("\"" + request.command + "\" carries no robot");
    }
    request.robots.push_back(robot);
  } else if (info->robot == RobotId::Required) {
    return invalid("\"" + request.command + "\" needs a robot");
  }
  if (call.command() == msg::COMMAND_FIRST_HALF ||
      call.command() == msg::COMMAND_FIRST_HALF_OVERTIME) {
    in_second_half_ = false;
  } else if (call.command() == msg::COMMAND_SECOND_HALF ||
             call.command() == msg::COMMAND_SECOND_HALF_OVERTIME) {
    in_second_half_ = true;
  }
  result.outcome = Outcome::Send;
  result.request = std::move(request);
  return result;
}

}  // namespace omni::refbox

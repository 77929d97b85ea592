#include "referee_bridge/refbox_command.hpp"

#include <array>
#include <utility>

namespace omni::referee_bridge {
namespace {

// In enum order; GAMEOVER is the name the RefBox code sends (the docs say GAME_OVER).
constexpr std::array<std::string_view, kCommandCount> kNames = {"START",
                                                                "STOP",
                                                                "DROP_BALL",
                                                                "PARK",
                                                                "FIRST_HALF",
                                                                "SECOND_HALF",
                                                                "FIRST_HALF_OVERTIME",
                                                                "SECOND_HALF_OVERTIME",
                                                                "HALF_TIME",
                                                                "END_GAME",
                                                                "GAMEOVER",
                                                                "RESET",
                                                                "WELCOME",
                                                                "KICKOFF",
                                                                "FREEKICK",
                                                                "GOALKICK",
                                                                "THROWIN",
                                                                "CORNER",
                                                                "PENALTY",
                                                                "GOAL",
                                                                "SUBGOAL",
                                                                "REPAIR",
                                                                "REPAIR_END",
                                                                "YELLOW_CARD",
                                                                "DOUBLE_YELLOW",
                                                                "RED_CARD",
                                                                "SUBSTITUTION",
                                                                "IS_ALIVE"};

}  // namespace

std::optional<Command> commandFromName(std::string_view name) {
  if (name == "GAME_OVER") return Command::GameOver;
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Command>(i);
  }
  return std::nullopt;
}

std::string_view commandName(Command command) {
  const auto i = static_cast<std::size_t>(command);
  return i < kNames.size() ? kNames[i] : std::string_view("?");
}

bool namesRobot(Command command) {
  switch (command) {
    case Command::Repair:
    case Command::RepairEnd:
    case Command::YellowCard:
    case Command::DoubleYellow:
    case Command::RedCard:
    case Command::Substitution:
    case Command::IsAlive:
      return true;
    default:
      return false;
  }
}

bool isTeamCommand(Command command) {
  switch (command) {
    case Command::Welcome:
    case Command::Kickoff:
    case Command::Freekick:
    case Command::Goalkick:
    case Command::Throwin:
    case Command::Corner:
    case Command::Penalty:
    case Command::Goal:
    case Command::Subgoal:
      return true;
    default:
      return namesRobot(command);  // every command about one robot is addressed to its team
  }
}

bool requiresRobot(Command command) {
  return command == Command::Substitution || command == Command::IsAlive;
}

}  // namespace omni::referee_bridge

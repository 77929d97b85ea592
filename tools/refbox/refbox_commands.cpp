#include "refbox_commands.hpp"

#include <array>

namespace omni::refbox {
namespace {

// name, team, robot, held_back, state_change
constexpr std::array<CommandInfo, 31> kTable{{
    {"START", false, RobotId::None, false, true},
    {"STOP", false, RobotId::None, false, true},
    {"DROP_BALL", false, RobotId::None, false, false},
    {"PARK", false, RobotId::None, false, false},
    {"FIRST_HALF", false, RobotId::None, false, true},
    {"SECOND_HALF", false, RobotId::None, false, true},
    {"FIRST_HALF_OVERTIME", false, RobotId::None, false, true},
    {"SECOND_HALF_OVERTIME", false, RobotId::None, false, true},
    {"HALF_TIME", false, RobotId::None, false, true},
    {"END_GAME", false, RobotId::None, false, true},
    {"END_PART", false, RobotId::None, false, true},
    // The real box sends GAMEOVER; the 2020 command table says GAME_OVER. Both are here so a
    // script can test that a client accepts either.
    {"GAMEOVER", false, RobotId::None, false, true},
    {"GAME_OVER", false, RobotId::None, false, true},
    {"RESET", false, RobotId::None, false, false},
    {"WELCOME", true, RobotId::None, false, false},
    {"KICKOFF", true, RobotId::None, false, false},
    {"FREEKICK", true, RobotId::None, false, false},
    {"GOALKICK", true, RobotId::None, false, false},
    {"THROWIN", true, RobotId::None, false, false},
    {"CORNER", true, RobotId::None, false, false},
    {"PENALTY", true, RobotId::None, false, false},
    {"GOAL", true, RobotId::None, false, false},
    {"SUBGOAL", true, RobotId::None, false, false},
    {"REPAIR", true, RobotId::Optional, true, false},
    {"REPAIR_END", true, RobotId::Optional, false, false},
    {"YELLOW_CARD", true, RobotId::Optional, true, false},
    {"DOUBLE_YELLOW", true, RobotId::Optional, true, false},
    {"RED_CARD", true, RobotId::Optional, true, false},
    {"SUBSTITUTION", true, RobotId::Required, false, false},
    {"IS_ALIVE", true, RobotId::Required, false, false},
    // The empty command some GUI states of the real box send, with a team.
    {"", true, RobotId::None, false, false},
}};

}  // namespace

std::span<const CommandInfo> commandTable() { return kTable; }

std::optional<CommandInfo> findCommand(std::string_view name) {
  for (const CommandInfo& info : kTable) {
    if (info.name == name) {
      return info;
    }
  }
  return std::nullopt;
}

}  // namespace omni::refbox

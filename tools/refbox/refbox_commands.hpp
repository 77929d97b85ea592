#pragma once
// The RefBox 2.x command table as omni-refbox speaks it (REFBOX.md; the strings of the real
// box's Comms.pde): which commands name a team, which carry a robotID, which the box holds back
// until the next game-state change (cards and repairs), and which are such a change.

#include <optional>
#include <span>
#include <string_view>

namespace omni::refbox {

/// What a robotID does for a command.
enum class RobotId {
  None,      ///< never carries one
  Optional,  ///< may carry one (one message per robot: REPAIR, REPAIR_END, cards)
  Required,  ///< always carries one (SUBSTITUTION, IS_ALIVE)
};

/// One row of the command table.
struct CommandInfo {
  std::string_view name;  ///< the "command" string on the wire ("" is the empty command)
  bool team;              ///< targetTeam names a team (else it is "")
  RobotId robot;
  bool held_back;     ///< kept until the next game-state change (cards, REPAIR)
  bool state_change;  ///< a game-state change: releases what is held back
};

/// Every command the box sends, WELCOME included (it sends WELCOME itself, privately).
std::span<const CommandInfo> commandTable();

/// The row of `name` (exact, upper case), or nothing for an unknown command.
std::optional<CommandInfo> findCommand(std::string_view name);

/// The WELCOME command: private, sent by the box after accepting a connection.
inline constexpr std::string_view kWelcome = "WELCOME";
/// RESET: broadcast, then every socket is closed.
inline constexpr std::string_view kReset = "RESET";

/// RefBox robotIDs are 1..99.
inline constexpr int kMinRobotId = 1;
inline constexpr int kMaxRobotId = 99;

}  // namespace omni::refbox

#pragma once
// The referee box's commands as the bridge's logic sees them, independent of the wire format
// (JSON of RefBox 2.x or the legacy one-byte protocol) and of DDS. Standard library only: the
// fuzzer (tests/fuzz/fuzz_refbox_parser.cpp) compiles this with clang++ on its own.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace omni::referee_bridge {

/// Every command of the RefBox 2.x table (REFBOX.md). GAMEOVER and GAME_OVER are one command.
enum class Command : std::uint8_t {
  Start,
  Stop,
  DropBall,
  Park,
  FirstHalf,
  SecondHalf,
  FirstHalfOvertime,
  SecondHalfOvertime,
  HalfTime,
  EndGame,
  GameOver,
  Reset,
  Welcome,
  Kickoff,
  Freekick,
  Goalkick,
  Throwin,
  Corner,
  Penalty,
  Goal,
  Subgoal,
  Repair,
  RepairEnd,
  YellowCard,
  DoubleYellow,
  RedCard,
  Substitution,
  IsAlive,
};
inline constexpr int kCommandCount = 28;

/// The command for a JSON "command" string (both GAMEOVER and GAME_OVER), or nullopt.
std::optional<Command> commandFromName(std::string_view name);
/// The RefBox's name of a command ("GAMEOVER" for GameOver, as the RefBox code sends it).
std::string_view commandName(Command command);
/// Whether the command is addressed to one team (KICKOFF, GOAL, cards, ...; WELCOME too).
bool isTeamCommand(Command command);
/// Whether the command is about one robot: cards, REPAIR, REPAIR_END, SUBSTITUTION, IS_ALIVE.
/// Only these read robotID; any other command ignores it.
bool namesRobot(Command command);
/// Whether the command needs a robotID 1..99 (SUBSTITUTION, IS_ALIVE).
bool requiresRobot(Command command);

/// A robot id of the RefBox: 1..99.
inline constexpr int kMinRobotId = 1;
inline constexpr int kMaxRobotId = 99;

/// One decoded referee message. The JSON protocol names the team by its id (target_team,
/// "224.16.32.N" or "224.16.32.N:1"); the legacy protocol names it by colour, which the decoder
/// turns into a slot (target_slot). Global commands have neither.
struct RefboxMessage {
  Command command = Command::Stop;
  std::string target_team;         ///< JSON: the targetTeam string ("" for none)
  std::optional<int> target_slot;  ///< legacy: 0 or 1
  int robot_id = 0;                ///< 1..99, 0 when the message names no robot
};

}  // namespace omni::referee_bridge

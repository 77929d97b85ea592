#pragma once
// The command language of omni-refbox's script (--script) and of a person at the terminal
// (--stdin). One command per line:
//
//   [TIME] COMMAND [TARGET] [ROBOT ...]      e.g.  2.5 KICKOFF A    8 SUBSTITUTION B 3 4
//   [TIME] RAW <text>                        the text as is, NUL appended (to test a client)
//
// TIME (script only): seconds since the script started, >= 0; lines run in time order (equal
// times in file order). COMMAND: a RefBox command (refbox_commands.hpp, any case), EMPTY for the
// empty command. TARGET (team commands only, required there): A / B (the first / second accepted
// connection) or a literal team id such as 224.16.32.127:1. ROBOT: robotIDs 1..99, required for
// SUBSTITUTION and IS_ALIVE, allowed for REPAIR, REPAIR_END and cards. WELCOME is not accepted:
// the box sends it itself. "#" starts a comment (except after RAW). Interactive only: help,
// status, quit.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "command_request.hpp"

namespace omni::refbox {

/// A line that does not parse; what() says why (with "line N: " in a script).
struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What one line asks for.
struct ParsedLine {
  enum class Kind { Empty, Command, Raw, Help, Status, Quit };
  Kind kind = Kind::Empty;
  CommandRequest request;  ///< Kind::Command
  std::string raw;         ///< Kind::Raw: the text to send (without its NUL)
};

/// One timed line of a script.
struct ScriptEntry {
  double time_s = 0.0;
  int line = 0;
  ParsedLine action;  ///< Kind::Command or Kind::Raw
};

/// Parses one interactive line (no time); throws ParseError.
ParsedLine parseCommandLine(std::string_view line);

/// Parses a whole script (every line timed; no help/status/quit); the entries sorted by time,
/// equal times in file order. Throws ParseError naming the line.
std::vector<ScriptEntry> parseScript(std::string_view text);

/// The help text for a person at the terminal: the syntax and every command.
std::string commandHelp();

}  // namespace omni::refbox

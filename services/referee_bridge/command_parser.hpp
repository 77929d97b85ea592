#pragma once
// The RefBox 2.x JSON command of one frame: {"command": ..., "targetTeam": ..., "robotID": ...},
// pretty-printed or compact, keys in any order, unknown extra keys ignored. nlohmann-json with
// exceptions off; standard library + nlohmann only (fuzzed).
//
// Outcomes:
// - a RefboxMessage: a known command with a valid target and robot id;
// - Ignored: the empty command "" the RefBox sends in some GUI states;
// - a ParseFailure: Junk (bytes that cannot be JSON text: control characters, invalid UTF-8),
//   Malformed (text that is not a JSON object of the expected shape: missing or non-string
//   command, a team command without targetTeam, a robot command's robotID outside 1..99,
//   nesting deeper than kMaxDepth), Unknown (a well-formed message with a command not in the
//   table).
// A global command's targetTeam is not used (cleared). robotID is read only for the commands
// about one robot (cards, REPAIR, REPAIR_END, SUBSTITUTION, IS_ALIVE): an integer or a string
// of digits, 0 or null meaning none, which SUBSTITUTION and IS_ALIVE refuse. Every other command
// ignores robotID, whatever it holds: a STOP is never dropped for a field it does not need.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "referee_bridge/refbox_command.hpp"

namespace omni::referee_bridge {

enum class ParseError : std::uint8_t { Junk, Malformed, Unknown };

/// "junk", "malformed" or "unknown".
std::string_view toString(ParseError error);

struct ParseFailure {
  ParseError error = ParseError::Malformed;
  std::string detail;  ///< one printable line for the log
};

/// The empty command: nothing to do, not an error.
struct Ignored {};

using ParseResult = std::variant<RefboxMessage, Ignored, ParseFailure>;

/// Deeper JSON nesting is refused before parsing (a command is two levels at most).
inline constexpr int kMaxDepth = 16;

ParseResult parseJsonCommand(std::string_view frame);

/// Whether `text` is valid UTF-8 without control characters other than tab, CR and LF.
bool isJsonText(std::string_view text);

/// `text` cut to `max` characters with non-printable bytes as \xNN, for log lines.
std::string printable(std::string_view text, std::size_t max = 60);

}  // namespace omni::referee_bridge

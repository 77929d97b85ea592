#pragma once
// The box's outgoing messages, byte for byte as the real RefBox writes them: a Processing
// JSONObject printed with toString() (2-space indent, "key": value, one key per line), keys in the
// order its hash map yields them (robotID, command, targetTeam), followed by a NUL byte.
//
//   {
//     "robotID": 3,
//     "command": "SUBSTITUTION",
//     "targetTeam": "224.16.32.127"
//   }\0

#include <string>

namespace omni::refbox {

/// One command message.
struct OutgoingCommand {
  std::string command;  ///< "STOP", "KICKOFF", ... ("" for the empty command)
  std::string target;   ///< targetTeam: a team id ("224.16.32.127", "224.16.32.127:1") or ""
  int robot = 0;        ///< robotID 1..99, 0: the message has no robotID key

  bool operator==(const OutgoingCommand&) const = default;
};

/// The message's bytes, NUL included.
std::string formatMessage(const OutgoingCommand& message);

}  // namespace omni::refbox

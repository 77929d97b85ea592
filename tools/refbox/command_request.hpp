#pragma once
// What a driver (script, person, arbiter) asks the box to send: a command, its target and the
// robots it is for. The box (refbox.hpp) resolves the target to a team id on the wire.

#include <string>
#include <vector>

namespace omni::refbox {

/// Whom a command is for.
struct TargetRef {
  enum class Kind {
    None,  ///< targetTeam "" (commands for both teams)
    Side,  ///< the team on side A (0: the first accepted connection) or B (1: the second)
    Raw,   ///< a team id given literally, e.g. "224.16.32.127:1"
  };
  Kind kind = Kind::None;
  int side = 0;
  std::string raw;

  static TargetRef none() { return {}; }
  static TargetRef onSide(int s) { return {Kind::Side, s, {}}; }
  static TargetRef literal(std::string id) { return {Kind::Raw, 0, std::move(id)}; }
  bool operator==(const TargetRef&) const = default;
};

/// One command to send; several robots make a burst of messages in one write (SUBSTITUTION,
/// IS_ALIVE) or one message per robot (REPAIR, cards).
struct CommandRequest {
  std::string command;
  TargetRef target;
  std::vector<int> robots;
  bool operator==(const CommandRequest&) const = default;
};

}  // namespace omni::refbox

#pragma once
// omni-refbox --auto: the simulated referee's calls (msg::ArbiterCall on arbiter/call) become
// RefBox commands. Every RefereeCommand has its wire string (GAME_OVER is sent as GAMEOVER, as
// the real box does; NONE as the empty command); WELCOME is refused (the box sends it itself).
// END_PART is sent as the real box's end-part button sends it (StateMachine.pde POPUP_ENDPART):
// HALF_TIME after FIRST_HALF or FIRST_HALF_OVERTIME (or before any half was called), END_GAME
// after SECOND_HALF or SECOND_HALF_OVERTIME; the box only declares the string "END_PART".
// Team slot k of a call is side k of the box (the k-th accepted connection); NO_TEAM is "".
// Each seq is sent once: a call whose seq is not above the last one taken is a duplicate
// (transient-local history delivered again, or a repeat).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "command_request.hpp"
#include "msg/match.h"

namespace omni::refbox {

/// The RefBox command string of `command` ("END_PART" for COMMAND_END_PART, which the mapper
/// resolves); nothing for WELCOME and for values outside the enum.
std::optional<std::string_view> refboxCommandName(msg::RefereeCommand command);

class ArbiterCallMapper {
 public:
  enum class Outcome { Send, Duplicate, Invalid };

  struct Result {
    Outcome outcome = Outcome::Invalid;
    CommandRequest request;  ///< Outcome::Send
    std::string reason;      ///< Outcome::Invalid / Duplicate: why it is not sent
  };

  /// Maps one call. Invalid: WELCOME or an unknown command, a team command without a team slot
  /// (0 or 1), a target slot other than 0, 1, msg::NO_TEAM, a robot above 99, a robot on a command
  /// that carries none, or SUBSTITUTION / IS_ALIVE without one. An invalid call still uses up
  /// its seq. A team target on a command for both teams is dropped (targetTeam ""), as the real
  /// box sends it.
  Result map(const msg::ArbiterCall& call);

  /// The last seq taken, if any.
  std::optional<std::uint32_t> lastSeq() const { return last_seq_; }

 private:
  std::optional<std::uint32_t> last_seq_;
  bool in_second_half_ = false;  // the last half called was SECOND_HALF or SECOND_HALF_OVERTIME
};

}  // namespace omni::refbox

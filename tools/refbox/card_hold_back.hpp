#pragma once
// The real box's hold-back of penalties (Team.pde checkflags): a yellow card, double yellow, red
// card or repair is not sent when the referee gives it, but at the next game-state change
// (START, STOP, a half beginning or ending, ...; refbox_commands.hpp marks them), just before
// that command. Other commands (set pieces, goals, substitutions) pass at once and do not release
// what is held. RESET discards what is held (the real box's reset clears the flags).

#include <vector>

#include "message_format.hpp"

namespace omni::refbox {

class CardHoldBack {
 public:
  /// Takes one message the referee gave; returns the messages to send now, in order (empty
  /// when `message` is held). Unknown commands pass at once.
  std::vector<OutgoingCommand> submit(const OutgoingCommand& message);

  /// The messages held, oldest first.
  const std::vector<OutgoingCommand>& held() const { return held_; }
  /// Forgets what is held.
  void clear() { held_.clear(); }

 private:
  std::vector<OutgoingCommand> held_;
};

}  // namespace omni::refbox

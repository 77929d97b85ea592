#include "card_hold_back.hpp"

#include "refbox_commands.hpp"

namespace omni::refbox {

std::vector<OutgoingCommand> CardHoldBack::submit(const OutgoingCommand& message) {
  const std::optional<CommandInfo> info = findCommand(message.command);
  if (info && info->held_back) {
    held_.push_back(message);
    return {};
  }
  if (message.command == kReset) {
    held_.clear();
    return {message};
  }
  if (info && info->state_change) {
    std::vector<OutgoingCommand> out = std::move(held_);
    held_.clear();
    out.push_back(message);
    return out;
  }
  return {message};
}

}  // namespace omni::refbox

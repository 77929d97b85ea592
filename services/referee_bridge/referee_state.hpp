#pragma once
// The kept game state as the referee/state message (idl/referee.idl).

#include "msg/referee.h"
#include "referee_bridge/game_state.hpp"
#include "referee_bridge/refbox_command.hpp"

namespace omni::referee_bridge {

msg::RefereeCommand toMessageCommand(Command command);
msg::RefereeStage toMessageStage(Stage stage);
msg::RefereeState toRefereeState(const GameState& state);

}  // namespace omni::referee_bridge

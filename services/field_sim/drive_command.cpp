#include "field_sim/drive_command.hpp"

#include <cmath>

namespace omni::field_sim {

std::string toString(RobotKey key) {
  return std::to_string(static_cast<int>(key.team)) + "/" + std::to_string(static_cast<int>(key.id));
}

bool commandValid(const RobotCommand& c, const CommandLimits& limits) {
  if (!std::isfinite(c.vx) || !std::isfinite(c.vy) || !std::isfinite(c.omega)) return false;
  return std::hypot(c.vx, c.vy) <= limits.max_speed && std::abs(c.omega) <= limits.max_omega &&
         c.kick_strength >= 0 && c.kick_strength <= kMaxKickStrength;
}

void CommandCounters::count(CommandStatus status) {
  switch (status) {
    case CommandStatus::kAccepted: ++accepted; break;
    case CommandStatus::kInvalid: ++invalid; break;
    case CommandStatus::kStale: ++stale; break;
    case CommandStatus::kEarly: ++early; break;
    case CommandStatus::kDuplicate: ++duplicate; break;
    case CommandStatus::kUnknownRobot: ++unknown_robot; break;
  }
}

}  // namespace omni::field_sim

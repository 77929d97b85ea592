#include "field_sim/lockstep_gate.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace omni::field_sim {

LockstepGate::LockstepGate(std::vector<RobotKey> robots, double timeout_ms, CommandLimits limits,
                           std::uint64_t first_tick)
    : timeout_ms_(timeout_ms), limits_(limits), tick_(first_tick) {
  if (!(timeout_ms > 0.0) || !std::isfinite(timeout_ms)) {
    throw std::invalid_argument("LockstepGate: timeout_ms must be positive and finite");
  }
  std::set<RobotKey> seen;
  for (const RobotKey& key : robots) {
    if (!seen.insert(key).second) {
      throw std::invalid_argument("LockstepGate: robots must be unique (" + toString(key) +
                                  " twice)");
    }
    slots_.push_back({key, false, std::nullopt});
  }
}

CommandStatus LockstepGate::offer(const RobotCommand& command) {
  auto status = [this](CommandStatus s) {
    counters_.commands.count(s);
    return s;
  };
  auto slot = std::find_if(slots_.begin(), slots_.end(),
                           [&](const Slot& s) { return s.key == command.robot; });
  if (slot == slots_.end()) return status(CommandStatus::kUnknownRobot);
  if (command.tick < tick_) return status(CommandStatus::kStale);
  if (command.tick > tick_) return status(CommandStatus::kEarly);
  if (slot->answered) return status(CommandStatus::kDuplicate);
  slot->answered = true;
  if (!commandValid(command, limits_)) return status(CommandStatus::kInvalid);
  slot->command = command;
  return status(CommandStatus::kAccepted);
}

bool LockstepGate::complete() const {
  return std::all_of(slots_.begin(), slots_.end(), [](const Slot& s) { return s.answered; });
}

bool LockstepGate::ready(double waited_ms) const {
  return complete() || waited_ms >= timeout_ms_;  // NaN compares false: no release
}

std::optional<GateRelease> LockstepGate::tryRelease(double waited_ms) {
  if (!ready(waited_ms)) return std::nullopt;
  GateRelease release;
  release.tick = tick_;
  release.timed_out = !complete();
  if (release.timed_out) release.missing = missing();
  for (Slot& s : slots_) {
    if (s.command) release.commands.push_back(*s.command);
    s.answered = false;
    s.command.reset();
  }
  ++counters_.releases;
  if (release.timed_out) {
    ++counters_.timeouts;
    counters_.missed_answers += release.missing.size();
  }
  ++tick_;
  return release;
}

std::vector<RobotKey> LockstepGate::missing() const {
  std::vector<RobotKey> out;
  for (const Slot& s : slots_) {
    if (!s.answered) out.push_back(s.key);
  }
  return out;
}

}  // namespace omni::field_sim

#pragma once
// When may the next lockstep tick run? The field simulator publishes tick k's sensor data and
// waits for every robot's drive command for tick k; then (or after a timeout, so one hung
// robot cannot stall a match) it runs the step to tick k+1. The gate decides; the caller owns
// the clock and passes the wall time waited as a number.

#include <cstdint>
#include <optional>
#include <vector>

#include "field_sim/drive_command.hpp"

namespace omni::field_sim {

/// The commands a release hands to FieldSimulation::step().
struct GateRelease {
  std::uint64_t tick = 0;                 ///< the tick the commands answer
  std::vector<RobotCommand> commands;     ///< the valid first command of each robot that sent one
  bool timed_out = false;                 ///< released by the timeout, not by completeness
  std::vector<RobotKey> missing;          ///< robots that had not answered (timeouts only)
};

/// Totals since construction.
struct GateCounters {
  CommandCounters commands;        ///< every offered command, by status
  std::uint64_t releases = 0;
  std::uint64_t timeouts = 0;      ///< releases by timeout
  std::uint64_t missed_answers = 0;  ///< robots missing, summed over the timeouts
};

/// Collects one answer per robot for the awaited tick and releases the tick when all have
/// answered or the wait reached the timeout. The first command of a robot for the awaited tick
/// is its answer, valid or not: an invalid one (commandValid false) is counted and withheld, so
/// the simulation holds that robot's last valid command; later ones for the same tick are
/// duplicates. Commands for released ticks are stale, for later ticks early; both are counted
/// and ignored, as are unknown robots.
class LockstepGate {
 public:
  /// Throws std::invalid_argument unless the keys are unique and timeout_ms is positive and
  /// finite.
  LockstepGate(std::vector<RobotKey> robots, double timeout_ms, CommandLimits limits = {},
               std::uint64_t first_tick = 0);

  /// Offers an arrived command; returns what became of it.
  CommandStatus offer(const RobotCommand& command);

  /// True iff every robot has answered the awaited tick.
  bool complete() const;
  /// True iff the tick may run: complete, or waited_ms ≥ the timeout.
  bool ready(double waited_ms) const;
  /// If ready(waited_ms): the tick's commands, and the gate then awaits the next tick.
  /// waited_ms is the wall time since the awaited tick's data went out (NaN counts as 0).
  std::optional<GateRelease> tryRelease(double waited_ms);

  /// The tick whose commands are awaited.
  std::uint64_t tick() const { return tick_; }
  /// Robots that have not answered the awaited tick yet, in construction order.
  std::vector<RobotKey> missing() const;
  const GateCounters& counters() const { return counters_; }
  double timeoutMs() const { return timeout_ms_; }

 private:
  struct Slot {
    RobotKey key;
    bool answered = false;
    std::optional<RobotCommand> command;
  };

  std::vector<Slot> slots_;
  double timeout_ms_;
  CommandLimits limits_;
  std::uint64_t tick_;
  GateCounters counters_;
};

}  // namespace omni::field_sim

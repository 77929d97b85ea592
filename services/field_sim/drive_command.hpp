#pragma once
// Drive commands as field_sim receives them: one per robot and tick, with the checks every
// command passes before it may move a simulated robot.

#include <compare>
#include <cstdint>
#include <string>

namespace omni::field_sim {

/// A robot's identity on the field: team slot (0 or 1) and shirt number (1..8), as in the IDL.
struct RobotKey {
  std::uint8_t team = 0;
  std::uint8_t id = 1;
  friend auto operator<=>(const RobotKey&, const RobotKey&) = default;
};

/// "team/id", for error messages and logs.
std::string toString(RobotKey key);

/// Largest kick strength (the kicker's 128 steps: 0 = no kick, 1..128).
inline constexpr int kMaxKickStrength = 128;

/// One robot's drive command for one tick: robot-frame velocity and an optional kick. `tick` is
/// the tick whose sensor data the command answers (stamp_ns / tick length on the DDS side).
/// kick_strength is an int so that out-of-range values arriving from the wire can be counted.
struct RobotCommand {
  RobotKey robot;
  std::uint64_t tick = 0;
  double vx = 0.0;     ///< [m/s], robot frame
  double vy = 0.0;     ///< [m/s], robot frame
  double omega = 0.0;  ///< [rad/s]
  int kick_strength = 0;
};

/// Bounds a command must respect to be applied: |(vx, vy)| ≤ max_speed, |ω| ≤ max_omega,
/// kick in 0..128, every value finite. The bounds reject garbage, not fast commands: a robot's
/// wheels saturate long before them (top speed ≈ 2.2 m/s).
struct CommandLimits {
  double max_speed = 5.0;   ///< [m/s]
  double max_omega = 20.0;  ///< [rad/s]
};

/// True iff every field is finite and within `limits`.
bool commandValid(const RobotCommand& command, const CommandLimits& limits);

/// What happened to an offered command.
enum class CommandStatus {
  kAccepted,      ///< first valid command of its robot for the awaited tick
  kInvalid,       ///< NaN/inf or out of range: dropped (the robot counts as having answered)
  kStale,         ///< for a tick already released
  kEarly,         ///< for a tick not yet awaited
  kDuplicate,     ///< its robot already answered this tick
  kUnknownRobot,  ///< no such robot in the simulation
};

/// Running totals per CommandStatus.
struct CommandCounters {
  std::uint64_t accepted = 0;
  std::uint64_t invalid = 0;
  std::uint64_t stale = 0;
  std::uint64_t early = 0;
  std::uint64_t duplicate = 0;
  std::uint64_t unknown_robot = 0;

  void count(CommandStatus status);
  friend bool operator==(const CommandCounters&, const CommandCounters&) = default;
};

}  // namespace omni::field_sim

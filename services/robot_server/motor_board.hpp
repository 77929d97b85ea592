#pragma once
// The motor board as the robot server's logic sees it: one call per control cycle with the
// wheel set points (and a kick), a call in between that reads the board's answers, and the
// board's health. Tmc200Board (tmc200_board.hpp) implements it over hw::tmc200::Driver; the
// unit tests implement it with a recording fake.
//
// Times are the service's time base in nanoseconds (simulated time in lockstep, the steady
// realtime clock otherwise) and must not decrease from call to call.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"

namespace omni::robot_server {

/// What the board's wheel feedback says about the motion since the previous report.
struct BoardFeedback {
  int lines = 0;                            ///< feedback lines this report covers (>= 1)
  std::array<double, 3> wheel_speeds{};     ///< [m/s], the latest line, board channel order
  core::Pose2 increment;                    ///< motion over `interval_ns`, robot frame at its start
  std::int64_t interval_ns = 0;             ///< 0 for the first line after an (re)initialisation
  std::int64_t measured_at_ns = 0;          ///< the latest line's measurement time (its SV's send time)
};

/// What one call did.
struct BoardReport {
  bool running = false;        ///< the board is initialised and takes set points
  bool command_sent = false;   ///< this cycle's SV (or the kick's SP1L) went out
  bool kick_started = false;   ///< a kick pulse started (the board keeps its previous set points)
  bool answer_missing = false; ///< a bounded wait for the answer ran out (Tmc200Board in lockstep)
  std::optional<BoardFeedback> feedback;  ///< new wheel feedback since the previous report
};

/// The board's state for robot/status and the health report.
struct BoardHealth {
  bool running = false;
  std::optional<double> battery_voltage;                ///< [V]
  bool kicker_ready = false;
  std::uint32_t error_flags = 0;                        ///< robot/status board_error_flags
  std::optional<std::array<double, 3>> motor_temperatures;  ///< [degC], board channel order
  std::string last_error;                               ///< most recent problem, "" if none yet
  std::uint64_t reinits = 0;                            ///< re-initialisations after the first
};

class MotorBoard {
 public:
  virtual ~MotorBoard() = default;
  /// One control cycle: the wheel speed set points [m/s, finite, within the wheel limit] and a
  /// kick strength (0 = none, 1..128).
  virtual BoardReport cycle(std::int64_t now_ns, const Eigen::Vector3d& wheel_speeds,
                            int kick_strength) = 0;
  /// Between cycles: reads the answers that arrived, runs the board's timeouts. Never blocks.
  virtual BoardReport service(std::int64_t now_ns) = 0;
  virtual BoardHealth health() const = 0;
};

}  // namespace omni::robot_server

#pragma once
// RobotServer: the robot server's logic without DDS. Drive commands in, wheel set points to
// the motor board, robot/odometry and robot/status out (thesis ch. 2.2.1).
//
// Pipeline per accepted command: checkDriveCommand (invalid → dropped, counted as
// invalid_messages, never sent) → saturation allocation with the configured priority → inverse
// kinematics → MotorBoard::cycle(now, wheels, kick).
//
// Pacing (services/README.md "Lockstep"):
// - lockstep: message-driven. Each accepted command runs one cycle at now = its stamp. A
//   sim/tick whose time is more than command_timeout after the last accepted command's stamp
//   (or any tick before the first command) runs one cycle with zero wheels at now = the tick's
//   time, at most one per tick time — after idle_answer_grace of wall-clock time without a
//   command (poll()), so that a tactics that is slow (starting up, a long solve) holds the
//   simulation instead of the simulation racing ahead on zero answers until every command
//   arrives after its deadline; a dead tactics costs the simulation that grace per tick. A command older than the newest time seen minus the
//   timeout, or older than the previous command, is dropped (dropped_messages).
// - realtime: onDriveCommand only stores the command (its receipt time starts the deadline);
//   onTimer (the 50 Hz loop) runs the cycle with it, or with zeros once it is older than
//   command_timeout. A command older than the previous one (by stamp) is dropped.
// In both a kick goes to the board once, with the first cycle that uses its command.
//
// Outputs: robot/odometry whenever the board reports new wheel feedback (stamped with the
// feedback's measurement time, i.e. the stamp of the command whose SV it answered); robot/status
// once per status period of the service's time (battery and winding temperatures 0 until the
// board reported them; board_temperature 0: the TMC200 reports none); a new board problem → a
// health error (the driver re-initialises the board by itself).

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/kinematics/saturation.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "frame/health_stats.hpp"
#include "msg/drive_command.h"
#include "msg/odometry.h"
#include "msg/robot_status.h"
#include "msg/sim_tick.h"
#include "robot_server/drive_pipeline.hpp"
#include "robot_server/motor_board.hpp"

namespace omni::robot_server {

/// Health counter names of the robot server (besides invalid_messages and dropped_messages).
inline constexpr const char* kDriveTimeouts = "drive_timeouts";          ///< fresh → stale commands
inline constexpr const char* kSaturatedCommands = "saturated_commands";  ///< reduced by the allocation
inline constexpr const char* kBoardReinits = "board_reinits";
inline constexpr const char* kAnswerWaitsExpired = "board_answer_waits_expired";

struct RobotServerConfig {
  int robot = 1;
  core::RobotGeometry geometry = core::RobotGeometry::fieldPlayer();
  core::MotionPriority priority = core::MotionPriority::kTranslation;
  std::int64_t command_timeout_ns = 100'000'000;
  std::int64_t status_period_ns = 1'000'000'000;
  bool lockstep = false;
  /// Lockstep: wall-clock wait of a tick without a fresh command before the zero answer; 0:
  /// at once (onTick itself answers).
  std::int64_t idle_answer_grace_ns = 0;
  DriveCommandLimits limits{};
};

/// What one call produced.
struct RobotServerOutput {
  bool accepted = false;   ///< the message was valid and taken (the caller observes its stamp)
  bool cycled = false;     ///< a board cycle ran
  std::optional<msg::Odometry> odometry;
  std::optional<msg::RobotStatus> status;
  std::optional<std::string> rejected;     ///< why the message was dropped (for a rate-limited log)
  std::optional<std::string> board_error;  ///< a new board problem (already in the health stats)
};

class RobotServer {
 public:
  /// `board` and `health` must outlive the server.
  RobotServer(RobotServerConfig config, MotorBoard& board, frame::HealthStats& health);

  /// A received drive command. `now_ns` is the service's clock at receipt (the start of the
  /// deadline in realtime; lockstep uses the stamp).
  RobotServerOutput onDriveCommand(const msg::DriveCommand& cmd, std::int64_t now_ns);
  /// A received sim/tick (lockstep; ignored, apart from validation, in realtime).
  /// `wall_ns`: a steady clock's time at receipt, for the idle-answer grace.
  RobotServerOutput onTick(const msg::SimTick& tick, std::int64_t wall_ns = 0);
  /// Lockstep: answers a tick that waited idle_answer_grace without a command (zero wheels).
  RobotServerOutput poll(std::int64_t wall_ns);
  /// The wall-clock time at which poll() has something to do, if any.
  std::optional<std::int64_t> pollDeadline() const;
  /// The realtime loop's cycle.
  RobotServerOutput onTimer(std::int64_t now_ns);
  /// Between cycles: the board's answers (odometry when feedback came), status when due.
  RobotServerOutput service(std::int64_t now_ns);

  /// Whether a cycle at `now_ns` would send zeros: no command yet, or the last one too old.
  bool commandStale(std::int64_t now_ns) const;
  /// The wheel speeds of the last cycle.
  const Eigen::Vector3d& lastWheels() const { return last_wheels_; }
  std::uint64_t cycles() const { return cycles_; }
  const RobotServerConfig& config() const { return config_; }

 private:
  RobotServerOutput cycle(std::int64_t now_ns);
  /// Lockstep: a tick at t wants a zero cycle (no fresh command, no cycle at t or later yet).
  bool idleCycleDue(std::int64_t t) const;
  void collect(std::int64_t now_ns, const BoardReport& report, RobotServerOutput& out);
  RobotServerOutput reject(std::string_view counter, std::string reason);

  RobotServerConfig config_;
  MotorBoard& board_;
  frame::HealthStats& health_;
  // The latest accepted command.
  std::optional<std::int64_t> command_time_;  ///< its stamp (lockstep) or receipt time (realtime)
  std::optional<std::int64_t> command_stamp_;
  Eigen::Vector3d command_wheels_ = Eigen::Vector3d::Zero();
  int pending_kick_ = 0;
  bool timeout_counted_ = false;
  // Time bookkeeping.
  std::optional<std::int64_t> newest_time_;   ///< newest tick or command time seen (lockstep)
  std::optional<std::int64_t> board_now_;     ///< the time of the last board call
  std::optional<std::int64_t> last_cycle_;    ///< the time of the last cycle
  std::optional<std::int64_t> last_status_;
  struct IdleTick {
    std::int64_t time_ns;   ///< the tick's simulated time
    std::int64_t wall_ns;   ///< when it arrived
  };
  std::optional<IdleTick> idle_tick_;  ///< a stale tick waiting for a command or the grace
  Eigen::Vector3d last_wheels_ = Eigen::Vector3d::Zero();
  std::uint64_t cycles_ = 0;
  std::uint32_t odometry_seq_ = 0;
  std::string last_board_error_;
  std::uint64_t reinits_seen_ = 0;
};

}  // namespace omni::robot_server

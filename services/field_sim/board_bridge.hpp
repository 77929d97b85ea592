#pragma once
// One robot's emulated TMC200 board on a pseudo-terminal, bridged to the simulated robot.
//
// robot_server talks to the board exactly as to a real one (hw/tmc200). The board's wheel
// model is the simulator: its feedback reports the simulated wheels' actual speeds, and each
// SV set point (in the board's velocity mode) becomes the robot's drive command for the tick,
// through the forward kinematics (3.3). An SV received after a tick was published counts as
// the robot's answer for that tick in lockstep; in a kick cycle (SP1L instead of SV) the answer
// is the whole pulse: the SP1L that fires and the SP1L that ends it.
//
// Kick strength through the pulse. The driver times the pulse on the PC (0.5–32 ms), and the
// board's clock stands still during a lockstep tick, so the edges of port 1 are timestamped
// with the board's clock plus the wall time since beginTick(): the pulse's duration as it
// passed the pty, which the nearest of the 128 strengths then decodes (kickStrengthOfPulse).
// Nothing else on the board sees that sub-tick time: feedback and odometry stay on tick time.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "core/kinematics/three_wheel.hpp"
#include "field_sim/drive_command.hpp"
#include "tmc200/emulator_host.hpp"
#include "tmc200/kicker.hpp"

namespace omni::field_sim {

class BoardBridge {
 public:
  BoardBridge(RobotKey robot, const core::RobotGeometry& geometry,
              const hw::tmc200::EmulatorConfig& board = {});

  RobotKey robot() const { return robot_; }
  /// The pty path robot_server opens.
  const std::string& port() const { return host_->path(); }

  /// Moves bytes between the pty and the board, waiting up to `wait` for input.
  void service(std::chrono::milliseconds wait);

  /// Marks the start of tick `tick`: answers from here on count for it.
  void beginTick(std::uint64_t tick);
  /// True once the board received an SV since beginTick(), or an SP1L pulse that has ended.
  bool answered() const;

  /// The drive command the board's set points and kicks amount to, for tick `tick`.
  RobotCommand command(std::uint64_t tick);

  /// The simulated wheels' actual speeds at the end of the tick, for the board's feedback;
  /// then the board's time advances by the tick.
  void finishTick(const Eigen::Vector3d& actual_wheel_speeds, std::chrono::nanoseconds tick);

  const hw::tmc200::Tmc200Emulator& board() const { return host_->emulator(); }

 private:
  RobotKey robot_;
  core::RobotGeometry geometry_;
  hw::tmc200::KickerConfig kicker_;
  std::unique_ptr<hw::tmc200::EmulatorHost> host_;
  std::array<double, 3> actual_{0.0, 0.0, 0.0};
  std::array<double, 3> setpoint_{0.0, 0.0, 0.0};
  bool enabled_ = false;
  std::uint64_t lines_at_tick_ = 0;
  std::chrono::steady_clock::time_point tick_began_ = std::chrono::steady_clock::now();
  int pending_kick_ = 0;
};

/// The kick strength (1..128, 0 for none) of a pulse seen on the board's port.
int kickStrengthOfPulse(const hw::tmc200::KickEvent& pulse, const hw::tmc200::KickerConfig& kicker);

}  // namespace omni::field_sim

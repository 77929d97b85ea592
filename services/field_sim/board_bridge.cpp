#include "field_sim/board_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace omni::field_sim {

BoardBridge::BoardBridge(RobotKey robot, const core::RobotGeometry& geometry,
                         const hw::tmc200::EmulatorConfig& board)
    : robot_(robot), geometry_(geometry) {
  hw::tmc200::EmulatorConfig config = board;
  config.wheel_hook = [this](const hw::tmc200::WheelHookInput& in) {
    enabled_ = std::all_of(in.enabled.begin(), in.enabled.end(), [](bool e) { return e; });
    setpoint_ = in.setpoint_mps;
    hw::tmc200::WheelHookOutput out;
    out.wheel_speed_mps = actual_;
    return out;
  };
  config.port_edge_clock = [this](std::chrono::nanoseconds board_now) {
    return board_now + std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::steady_clock::now() - tick_began_);
  };
  host_ = std::make_unique<hw::tmc200::EmulatorHost>(std::move(config));
}

void BoardBridge::service(std::chrono::milliseconds wait) { host_->service(wait); }

void BoardBridge::beginTick(std::uint64_t /*tick*/) {
  lines_at_tick_ = host_->emulator().counters().lines_received;
  tick_began_ = std::chrono::steady_clock::now();
}

bool BoardBridge::answered() const {
  // A cycle's command is an SV, or a kick pulse (SP1L fire ... SP1L 0) in a kick cycle; status
  // polls (GADC, GWTEM) are not. A pulse still running is no answer yet: ending the tick would
  // cut it at the tick's length.
  const auto& board = host_->emulator();
  const std::uint64_t fresh = board.counters().lines_received - lines_at_tick_;
  const auto& lines = board.receivedLines();
  const std::size_t n = std::min<std::size_t>(fresh, lines.size());
  bool kick_line = false;
  for (std::size_t i = lines.size() - n; i < lines.size(); ++i) {
    if (lines[i].rfind("SV", 0) == 0) return true;
    if (lines[i].rfind("SP1L", 0) == 0) kick_line = true;
  }
  return kick_line && (board.port1() & 1) == 0;
}

RobotCommand BoardBridge::command(std::uint64_t tick) {
  for (const hw::tmc200::KickEvent& pulse : host_->emulator().takeKickEvents()) {
    pending_kick_ = std::max(pending_kick_, kickStrengthOfPulse(pulse, kicker_));
  }
  // The board only drives in velocity mode with every motor enabled (after init, before the
  // watchdog trips); otherwise the wheels get no set point.
  const bool driving = enabled_ && host_->emulator().mode() == host_->emulator().config().mode_velocity &&
                       !host_->emulator().watchdogStopped();
  Eigen::Vector3d wheels(setpoint_[0], setpoint_[1], setpoint_[2]);
  if (!driving || !wheels.allFinite()) wheels.setZero();
  const Eigen::Vector3d v = core::forwardKinematicsRobot(geometry_, wheels);
  RobotCommand cmd;
  cmd.robot = robot_;
  cmd.tick = tick;
  cmd.vx = v.x();
  cmd.vy = v.y();
  cmd.omega = v.z();
  cmd.kick_strength = pending_kick_;
  pending_kick_ = 0;
  return cmd;
}

void BoardBridge::finishTick(const Eigen::Vector3d& actual_wheel_speeds,
                             std::chrono::nanoseconds tick) {
  for (int i = 0; i < 3; ++i) actual_[static_cast<std::size_t>(i)] = actual_wheel_speeds(i);
  host_->advance(tick);
  const auto kicks = host_->emulator().takeKickEvents();
  for (const auto& pulse : kicks) pending_kick_ = std::max(pending_kick_, kickStrengthOfPulse(pulse, kicker_));
}

int kickStrengthOfPulse(const hw::tmc200::KickEvent& pulse, const hw::tmc200::KickerConfig& kicker) {
  // The strength whose pulse (level, duration) is closest to the one seen on the port.
  int best = 0;
  double best_error = std::numeric_limits<double>::infinity();
  for (int s = 1; s <= hw::tmc200::kKickStrengths; ++s) {
    const hw::tmc200::KickPulse p = hw::tmc200::kickPulse(s, kicker);
    if (p.high_level != pulse.high_level) continue;
    const double error = std::abs(static_cast<double>((p.duration - pulse.duration).count()));
    if (error < best_error) {
      best_error = error;
      best = s;
    }
  }
  return best;
}

}  // namespace omni::field_sim

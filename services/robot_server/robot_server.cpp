#include "robot_server/robot_server.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace omni::robot_server {

RobotServer::RobotServer(RobotServerConfig config, MotorBoard& board, frame::HealthStats& health)
    : config_(std::move(config)), board_(board), health_(health) {
  if (config_.command_timeout_ns <= 0) {
    throw std::invalid_argument("RobotServer: command_timeout_ns must be positive");
  }
  if (config_.status_period_ns <= 0) {
    throw std::invalid_argument("RobotServer: status_period_ns must be positive");
  }
}

RobotServerOutput RobotServer::reject(std::string_view counter, std::string reason) {
  health_.count(counter);
  RobotServerOutput out;
  out.rejected = std::move(reason);
  return out;
}

bool RobotServer::commandStale(std::int64_t now_ns) const {
  return !command_time_ || now_ns - *command_time_ > config_.command_timeout_ns;
}

bool RobotServer::idleCycleDue(std::int64_t t) const {
  return commandStale(t) && (!last_cycle_ || t > *last_cycle_);
}

RobotServerOutput RobotServer::onDriveCommand(const msg::DriveCommand& cmd, std::int64_t now_ns) {
  if (auto problem = checkDriveCommand(cmd, config_.robot, config_.limits)) {
    return reject(frame::kInvalidMessages, std::move(*problem));
  }
  const std::int64_t stamp = cmd.stamp_ns();
  if (command_stamp_ && stamp < *command_stamp_) {
    return reject(frame::kDroppedMessages, "drive command older than the previous one (seq " +
                                               std::to_string(cmd.seq()) + ")");
  }
  if (config_.lockstep && newest_time_ && stamp < *newest_time_ - config_.command_timeout_ns) {
    return reject(frame::kDroppedMessages, "drive command arrived after its deadline (seq " +
                                               std::to_string(cmd.seq()) + ")");
  }
  const WheelSetpoints setpoints = wheelSetpoints(
      config_.geometry, config_.priority, Eigen::Vector3d(cmd.vx(), cmd.vy(), cmd.omega()));
  if (setpoints.saturated) health_.count(kSaturatedCommands);
  command_wheels_ = setpoints.wheels;
  command_stamp_ = stamp;
  command_time_ = config_.lockstep ? stamp : now_ns;
  timeout_counted_ = false;
  if (cmd.kick_strength() > 0) pending_kick_ = cmd.kick_strength();
  if (!config_.lockstep) {
    RobotServerOutput out;
    out.accepted = true;
    return out;
  }
  newest_time_ = std::max(newest_time_.value_or(stamp), stamp);
  idle_tick_.reset();  // this command's cycle answers the waiting tick
  RobotServerOutput out = cycle(stamp);
  out.accepted = true;
  return out;
}

RobotServerOutput RobotServer::onTick(const msg::SimTick& tick, std::int64_t wall_ns) {
  const std::int64_t t = tick.sim_time_ns();
  if (t < 0) return reject(frame::kInvalidMessages, "sim/tick with negative time");
  if (!config_.lockstep) {
    RobotServerOutput out;
    out.accepted = true;
    return out;
  }
  newest_time_ = std::max(newest_time_.value_or(t), t);
  RobotServerOutput out;
  if (idleCycleDue(t)) {
    if (config_.idle_answer_grace_ns <= 0) {
      out = cycle(t);
    } else if (!idle_tick_ || t > idle_tick_->time_ns) {
      idle_tick_ = IdleTick{t, wall_ns};
    }
  }
  out.accepted = true;
  return out;
}

std::optional<std::int64_t> RobotServer::pollDeadline() const {
  if (!idle_tick_) return std::nullopt;
  return idle_tick_->wall_ns + config_.idle_answer_grace_ns;
}

RobotServerOutput RobotServer::poll(std::int64_t wall_ns) {
  RobotServerOutput out;
  if (!idle_tick_ || wall_ns < *pollDeadline()) return out;
  const std::int64_t t = idle_tick_->time_ns;
  idle_tick_.reset();
  if (idleCycleDue(t)) out = cycle(t);
  return out;
}

RobotServerOutput RobotServer::onTimer(std::int64_t now_ns) { return cycle(now_ns); }

RobotServerOutput RobotServer::cycle(std::int64_t now_ns) {
  const std::int64_t now = std::max(now_ns, board_now_.value_or(now_ns));
  const bool fresh = !commandStale(now);
  if (!fresh && command_time_ && !timeout_counted_) {
    health_.count(kDriveTimeouts);
    timeout_counted_ = true;
  }
  const Eigen::Vector3d wheels = fresh ? command_wheels_ : Eigen::Vector3d::Zero();
  const int kick = fresh ? pending_kick_ : 0;
  pending_kick_ = 0;
  board_now_ = now;
  const BoardReport report = board_.cycle(now, wheels, kick);
  last_wheels_ = wheels;
  last_cycle_ = now;
  ++cycles_;
  if (report.answer_missing) health_.count(kAnswerWaitsExpired);
  RobotServerOutput out;
  out.cycled = true;
  collect(now, report, out);
  return out;
}

RobotServerOutput RobotServer::service(std::int64_t now_ns) {
  const std::int64_t now = std::max(now_ns, board_now_.value_or(now_ns));
  board_now_ = now;
  RobotServerOutput out;
  collect(now, board_.service(now), out);
  return out;
}

void RobotServer::collect(std::int64_t now_ns, const BoardReport& report, RobotServerOutput& out) {
  if (report.feedback) {
    const BoardFeedback& f = *report.feedback;
    msg::Odometry odo;
    odo.robot(static_cast<std::uint8_t>(config_.robot));
    odo.seq(odometry_seq_++);
    odo.stamp_ns(f.measured_at_ns);
    odo.interval_ns(f.interval_ns);
    odo.wheel_speeds(f.wheel_speeds);
    msg::Pose2D increment;
    increment.x(f.increment.x);
    increment.y(f.increment.y);
    increment.theta(f.increment.theta);
    odo.increment(increment);
    out.odometry = odo;
  }
  const BoardHealth h = board_.health();
  if (h.reinits > reinits_seen_) {
    health_.count(kBoardReinits, h.reinits - reinits_seen_);
    reinits_seen_ = h.reinits;
  }
  if (!h.last_error.empty() && h.last_error != last_board_error_) {
    last_board_error_ = h.last_error;
    health_.reportError(now_ns, "motor board: " + h.last_error);
    out.board_error = h.last_error;
  }
  if (!last_status_ || now_ns - *last_status_ >= config_.status_period_ns) {
    last_status_ = now_ns;
    msg::RobotStatus status;
    status.robot(static_cast<std::uint8_t>(config_.robot));
    status.stamp_ns(now_ns);
    status.battery_voltage(h.battery_voltage.value_or(0.0));
    status.kicker_ready(h.kicker_ready);
    status.board_error_flags(h.error_flags);
    status.motor_temperatures(h.motor_temperatures.value_or(std::array<double, 3>{0.0, 0.0, 0.0}));
    status.board_temperature(0.0);
    out.status = status;
  }
}

}  // namespace omni::robot_server

#include "robot_server/tmc200_board.hpp"

#include <algorithm>
#include <thread>
#include <utility>

#include "tmc200/odometry.hpp"
#include "tmc200/serial_port.hpp"

namespace omni::robot_server {

namespace tmc = hw::tmc200;
using SteadyClock = std::chrono::steady_clock;

Tmc200Board::Tmc200Board(const std::string& port, int baud, tmc::DriverConfig config,
                         std::chrono::milliseconds answer_wait)
    : driver_(std::make_unique<tmc::SerialPort>(port, baud), std::move(config)),
      answer_wait_(std::max(answer_wait, std::chrono::milliseconds(0))) {}

Tmc200Board::~Tmc200Board() = default;

BoardReport Tmc200Board::cycle(std::int64_t now_ns, const Eigen::Vector3d& wheel_speeds,
                               int kick_strength) {
  const tmc::Nanos now(now_ns);
  const int kick = std::clamp(kick_strength, 0, tmc::kKickStrengths);
  tmc::CycleResult r = driver_.cycle(now, wheel_speeds, kick);
  bool sent = r.setpoint_sent || r.kick.has_value();
  bool kicked = r.kick.has_value();
  harvest();
  bool missing = false;
  if (answer_wait_.count() > 0) {
    missing = !awaitAnswers(now);
    if (!sent && driver_.state() == tmc::DriverState::kRunning) {
      // The board became ready during the wait: this cycle's set points go out now.
      r = driver_.cycle(now, wheel_speeds, kick);
      sent = r.setpoint_sent || r.kick.has_value();
      kicked = r.kick.has_value();
      harvest();
      missing = !awaitAnswers(now);
    }
    if (kicked && r.kick) missing = !runPulse(now, *r.kick) || missing;
  }
  BoardReport out = report();
  out.command_sent = sent;
  out.kick_started = kicked;
  out.answer_missing = missing;
  return out;
}

BoardReport Tmc200Board::service(std::int64_t now_ns) {
  driver_.service(tmc::Nanos(now_ns));
  harvest();
  return report();
}

bool Tmc200Board::runPulse(tmc::Nanos now, const tmc::KickPulse& pulse) {
  // The simulated board's clock stands still during the cycle, so the pulse runs in real time
  // here and its end (SP1L 0) goes out at the pulse's end in the driver's time.
  std::this_thread::sleep_for(pulse.duration);
  const tmc::Nanos end = now + pulse.duration;
  driver_.service(end);
  harvest();
  return awaitAnswers(end);
}

bool Tmc200Board::awaitAnswers(tmc::Nanos now) {
  const auto until = SteadyClock::now() + answer_wait_;
  while (driver_.pendingCommands() > 0) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(until - SteadyClock::now());
    if (left.count() <= 0) return false;
    if (!driver_.waitReadable(left)) {
      if (!driver_.status().port_open) return false;
      continue;  // nothing came: the loop ends at the deadline
    }
    driver_.service(now);
    harvest();
  }
  return true;
}

void Tmc200Board::harvest() {
  const std::uint64_t lines = driver_.counters().feedback_lines;
  if (lines == seen_lines_) return;
  const int fresh = static_cast<int>(lines - seen_lines_);
  seen_lines_ = lines;
  const std::optional<tmc::Feedback>& latest = driver_.latestFeedback();
  if (!latest || !latest->has_velocity) return;
  const tmc::Feedback& f = *latest;
  core::Pose2 increment = f.increment;
  tmc::Nanos interval = f.interval;
  if (fresh > 1 && seen_measured_at_ && f.measured_at > *seen_measured_at_ &&
      f.interval > tmc::Nanos(0)) {
    interval = f.measured_at - *seen_measured_at_;
    const double dt = std::chrono::duration<double>(
                          std::min(interval, driver_.config().odometry_max_interval))
                          .count();
    increment = tmc::poseIncrement(f.robot_velocity, dt);
  }
  seen_measured_at_ = f.measured_at;
  BoardFeedback& acc = feedback_ ? *feedback_ : feedback_.emplace();
  acc.lines += fresh;
  for (int i = 0; i < 3; ++i) acc.wheel_speeds[static_cast<std::size_t>(i)] = f.wheel_speeds_mps(i);
  acc.increment = acc.increment.compose(increment);
  acc.interval_ns += interval.count();
  acc.measured_at_ns = f.measured_at.count();
}

BoardReport Tmc200Board::report() {
  BoardReport out;
  out.running = driver_.state() == tmc::DriverState::kRunning;
  out.feedback = std::exchange(feedback_, std::nullopt);
  return out;
}

BoardHealth Tmc200Board::health() const {
  const tmc::DriverStatus& s = driver_.status();
  BoardHealth h;
  h.running = s.state == tmc::DriverState::kRunning;
  h.battery_voltage = s.battery_voltage;
  h.kicker_ready = s.kicker_ready;
  h.error_flags = s.boardErrorFlags();
  if (s.winding_temperatures_c) {
    const Eigen::Vector3d& t = *s.winding_temperatures_c;
    h.motor_temperatures = std::array<double, 3>{t(0), t(1), t(2)};
  }
  h.last_error = s.last_error;
  h.reinits = s.counters.reinits;
  return h;
}

}  // namespace omni::robot_server

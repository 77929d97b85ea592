#include "tmc200/driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "tmc200/odometry.hpp"

namespace omni::hw::tmc200 {
namespace {

using std::chrono::duration;
using std::chrono::duration_cast;

double toSeconds(Nanos t) { return duration<double>(t).count(); }

void requireRange(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(std::string("DriverConfig: ") + field + " must be in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                std::to_string(value));
  }
}

void requireDuration(const char* field, Nanos value, Nanos lo, Nanos hi) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string("DriverConfig: ") + field + " must be in [" +
                                std::to_string(toSeconds(lo)) + ", " + std::to_string(toSeconds(hi)) +
                                "] s, got " + std::to_string(toSeconds(value)) + " s");
  }
}

bool accepts(AnswerKind expected, AnswerKind got) {
  if (expected == got) return true;
  // A board at SSEND 0 (or one that was reset to it) answers SV with OK.
  return expected == AnswerKind::kFeedback && got == AnswerKind::kOk;
}

Eigen::Vector3d toVector(const std::array<int, 3>& a, double scale) {
  return Eigen::Vector3d(a[0], a[1], a[2]) * scale;
}

}  // namespace

void DriverConfig::validate() const {
  using namespace std::chrono;
  requireRange("control_mode", control_mode, 0, 9);
  requireRange("send_level", send_level, 0, 5);
  requireRange("senco_distance", senco_distance, -1, 65535);
  requireRange("ping_tries", ping_tries, 1, 1000);
  requireDuration("ping_timeout", ping_timeout, milliseconds(1), seconds(10));
  requireDuration("answer_timeout", answer_timeout, milliseconds(1), seconds(10));
  requireRange("max_unanswered", max_unanswered, 1, 10000);
  requireRange("reinit_after_mismatches", reinit_after_mismatches, 1, 10000);
  for (const PidGains& g : gains) {
    requireRange("gains.kp", g.kp, 0, 1000);
    requireRange("gains.ki", g.ki, 0, 1000);
    requireRange("gains.kd", g.kd, 0, 1000);
  }
  requireRange("current_max_ma", current_max_ma, 1.0, 10000.0);
  requireRange("current_nominal_ma", current_nominal_ma, 1.0, current_max_ma);
  requireRange("thermal_model.tw", thermal_model.tw, 1, 100);
  requireRange("thermal_model.ktn", thermal_model.ktn, 1, 100);
  requireRange("thermal_model.ktz", thermal_model.ktz, 1, 100);
  requireRange("thermal_switch.off_above_c", thermal_switch.off_above_c, 1, 255);
  requireRange("thermal_switch.on_below_c", thermal_switch.on_below_c, 0,
               thermal_switch.off_above_c - 1);
  requireRange("watchdog_10ms", watchdog_10ms, 0, 65535);
  kicker.validate();
  requireRange("supply_ticks_per_volt", supply_ticks_per_volt, 0.01, 10000.0);
  requireRange("supply_offset_v", supply_offset_v, -100.0, 100.0);
  requireRange("current_full_scale_a", current_full_scale_a, 0.1, 1000.0);
  requireDuration("status_poll_interval", status_poll_interval, Nanos(0), seconds(3600));
  requireDuration("reconnect_backoff_min", reconnect_backoff_min, milliseconds(1), seconds(60));
  requireDuration("reconnect_backoff_max", reconnect_backoff_max, reconnect_backoff_min, seconds(600));
  requireDuration("odometry_max_interval", odometry_max_interval, milliseconds(1), seconds(10));
  requireRange("write_timeout", static_cast<double>(write_timeout.count()), 1.0, 10000.0);
  requireRange("max_line_length", static_cast<double>(max_line_length), 16.0, 65536.0);
}

const char* toString(DriverState state) {
  switch (state) {
    case DriverState::kDisconnected: return "disconnected";
    case DriverState::kPinging: return "pinging";
    case DriverState::kConfiguring: return "configuring";
    case DriverState::kRunning: return "running";
  }
  return "unknown";
}

std::uint32_t DriverStatus::boardErrorFlags() const {
  std::uint32_t flags = static_cast<std::uint32_t>(power_stage_errors.value_or(0)) & 0xffffu;
  flags |= (static_cast<std::uint32_t>(cutout_flags.value_or(0)) & 0x7u) << 16;
  if (state != DriverState::kRunning) flags |= 1u << 24;
  return flags;
}

Driver::Driver(std::unique_ptr<ByteStream> port, DriverConfig config)
    : port_(std::move(port)),
      config_(std::move(config)),
      assembler_((config_.validate(), config_.max_line_length)),
      kicker_(config_.kicker),
      backoff_(config_.reconnect_backoff_min) {
  if (!port_) throw std::invalid_argument("Driver: port must not be null");
}

Driver::~Driver() { close(); }

bool Driver::waitReadable(std::chrono::milliseconds timeout) {
  if (!port_->isOpen()) return false;
  try {
    return port_->waitReadable(timeout);
  } catch (const std::system_error& e) {
    status_.last_error = e.what();
    return false;
  }
}

// ---- sending -----------------------------------------------------------------------------

bool Driver::send(const Command& command, Purpose purpose, Nanos now) {
  if (!port_->isOpen()) return false;
  const std::string line = encodeCommand(command);
  try {
    port_->write(line, config_.write_timeout);
  } catch (const std::system_error& e) {
    portLost(now, e.what());
    return false;
  }
  ++status_.counters.commands_sent;
  status_.counters.bytes_sent += line.size();
  const AnswerKind expect = expectedAnswer(command);
  if (expect != AnswerKind::kNone) pending_.push_back(Pending{command, expect, purpose, now});
  return true;
}

CycleResult Driver::cycle(Nanos now, const Eigen::Vector3d& wheel_speeds_mps, int kick_strength) {
  if (kick_strength < 0 || kick_strength > kKickStrengths) {
    throw std::invalid_argument("Driver::cycle: kick_strength must be 0..128, got " +
                                std::to_string(kick_strength));
  }
  service(now);
  CycleResult result;
  if (status_.state == DriverState::kRunning) {
    std::optional<KickPulse> pulse;
    if (kick_strength > 0) {
      pulse = kicker_.start(kick_strength, now);
      if (!pulse) ++status_.counters.kicks_rejected;
    }
    if (pulse) {
      if (send(SetPort1{pulse->port_value}, Purpose::kKick, now)) {
        ++status_.counters.kicks;
        result.kick = pulse;
      } else {
        kicker_.end();
      }
    } else {
      SetVelocity sv;
      if (!wheel_speeds_mps.allFinite()) {
        ++status_.counters.nonfinite_setpoints;
      } else {
        const double limit = config_.units.maxWheelSpeed();
        if (wheel_speeds_mps.cwiseAbs().maxCoeff() > limit * (1.0 + 0.5 / kSpeedFullScale)) {
          ++status_.counters.clipped_setpoints;
        }
        for (int i = 0; i < 3; ++i) sv.setpoints[i] = config_.units.toUnits(wheel_speeds_mps(i));
      }
      if (send(sv, Purpose::kSetpoint, now)) {
        last_setpoints_ = sv.setpoints;
        result.setpoint_sent = true;
      }
    }
  }
  updateKickerReady(now);
  result.state = status_.state;
  result.new_feedback = new_feedback_;
  result.odometry_increment = odometry_acc_;
  result.odometry_interval = odometry_acc_interval_;
  result.feedback = latest_;
  new_feedback_ = 0;
  odometry_acc_ = core::Pose2{};
  odometry_acc_interval_ = Nanos(0);
  return result;
}

// ---- the service loop --------------------------------------------------------------------

void Driver::service(Nanos now) {
  if (status_.state == DriverState::kDisconnected) {
    if (now >= next_open_) tryOpen(now);
    updateKickerReady(now);
    return;
  }
  readInput(now);
  if (status_.state != DriverState::kDisconnected) expireTimeouts(now);
  if (status_.state != DriverState::kDisconnected &&
      consecutive_unanswered_ > config_.max_unanswered) {
    reinitialize(now, "connection lost: " + std::to_string(consecutive_unanswered_) +
                          " commands in a row without an answer");
  }
  if (kicker_.endDue(now) && status_.state != DriverState::kDisconnected) {
    kicker_.end();
    send(SetPort1{0}, Purpose::kKick, now);
  }
  advanceInit(now);
  pollStatus(now);
  updateKickerReady(now);
}

void Driver::readInput(Nanos now) {
  if (!port_->isOpen()) return;
  std::string bytes;
  try {
    bytes = port_->readAvailable();
  } catch (const std::system_error& e) {
    portLost(now, e.what());
    return;
  }
  status_.counters.bytes_received += bytes.size();
  assembler_.feed(bytes);
  status_.counters.overlong_lines = assembler_.overlongLines();
  while (auto line = assembler_.nextLine()) {
    handleLine(*line, now);
    if (status_.state == DriverState::kDisconnected) return;
  }
}

void Driver::handleLine(const std::string& line, Nanos now) {
  ++status_.counters.lines_received;
  ParseResult<Answer> parsed = parseAnswer(line);
  if (std::holds_alternative<ParseError>(parsed)) {
    ++status_.counters.garbled_lines;
    status_.last_error = "garbled answer: " + std::get<ParseError>(parsed).message;
    // Most likely the answer to the oldest command, damaged on the line.
    if (!pending_.empty()) pending_.pop_front();
    return;
  }
  const Answer& answer = std::get<Answer>(parsed);
  const AnswerKind kind = kindOf(answer);
  std::size_t match = pending_.size();
  if (std::holds_alternative<ErrAnswer>(answer)) {
    if (!pending_.empty()) match = 0;
  } else {
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (accepts(pending_[i].expect, kind)) {
        match = i;
        break;
      }
    }
  }
  if (match == pending_.size()) {
    ++status_.counters.unexpected_answers;
    return;
  }
  status_.counters.unanswered += match;
  for (std::size_t i = 0; i < match; ++i) pending_.pop_front();
  const Pending p = std::move(pending_.front());
  pending_.pop_front();
  consecutive_unanswered_ = 0;
  ++status_.counters.answers_matched;
  handleAnswer(p, answer, now);
}

void Driver::handleAnswer(const Pending& p, const Answer& answer, Nanos now) {
  const bool is_err = std::holds_alternative<ErrAnswer>(answer);
  if (is_err) ++status_.counters.err_answers;
  switch (p.purpose) {
    case Purpose::kPing:
      if (!is_err && status_.state == DriverState::kPinging) {
        status_.state = DriverState::kConfiguring;
        buildInitSequence();
      }
      return;
    case Purpose::kInit:
      if (is_err && status_.state == DriverState::kConfiguring) {
        initFailed(now, "board rejected " + std::string(keywordOf(p.command)) + " during init");
      }
      return;
    case Purpose::kOptionalInit:
      if (std::holds_alternative<SetWatchdog>(p.command)) status_.watchdog_active = !is_err;
      return;
    case Purpose::kSetpoint:
      if (const auto* fb = std::get_if<FeedbackAnswer>(&answer)) {
        handleFeedback(p, *fb, now);
      } else {
        noteSetpointAnswer(!is_err && config_.send_level == 0, now);
      }
      return;
    case Purpose::kKick:
      if (is_err) status_.last_error = "board rejected SP1L";
      return;
    case Purpose::kPoll:
      if (const auto* m = std::get_if<ModeAnswer>(&answer)) {
        status_.board_mode = m->mode;
        if (m->mode != config_.control_mode && status_.state == DriverState::kRunning) {
          reinitialize(now, "board reports mode " + std::to_string(m->mode) + " instead of " +
                                std::to_string(config_.control_mode) + " (reset?)");
        }
      } else if (const auto* s = std::get_if<SupplyAnswer>(&answer)) {
        status_.battery_voltage =
            supplyTicksToVolt(s->ticks, config_.supply_ticks_per_volt, config_.supply_offset_v);
      } else if (const auto* t = std::get_if<TemperatureAnswer>(&answer)) {
        status_.winding_temperatures_c = toVector(t->celsius, 1.0);
      }
      return;
  }
}

bool Driver::feedbackFitsLevel(const FeedbackAnswer& fb) const {
  // Only the groups TMC200.md confirms per level; D and dT are not checked (content inferred).
  const int level = config_.send_level;
  if (level >= 1 && !fb.velocity) return false;
  if (level >= 2 && !fb.current) return false;
  if (level >= 3 && !fb.counter) return false;
  if (level >= 5 && (!fb.pwm || !fb.supply_ticks)) return false;
  if (level < 5 && fb.pwm) return false;
  return true;
}

void Driver::noteSetpointAnswer(bool consistent, Nanos now) {
  if (consistent) {
    consecutive_mismatches_ = 0;
    return;
  }
  ++status_.counters.level_mismatches;
  if (++consecutive_mismatches_ >= config_.reinit_after_mismatches &&
      status_.state == DriverState::kRunning) {
    reinitialize(now, "SV answers do not match SSEND " + std::to_string(config_.send_level) +
                          " (board reset?)");
  }
}

void Driver::handleFeedback(const Pending& p, const FeedbackAnswer& fb, Nanos now) {
  ++status_.counters.feedback_lines;
  noteSetpointAnswer(feedbackFitsLevel(fb), now);
  Feedback f;
  f.sequence = feedback_sequence_++;
  f.measured_at = p.sent_at;
  f.received_at = now;
  f.raw = fb;
  if (fb.velocity) {
    f.has_velocity = true;
    for (int i = 0; i < 3; ++i) {
      f.wheel_speeds_mps(i) = config_.units.toMetresPerSecond((*fb.velocity)[i]);
    }
    f.robot_velocity = core::forwardKinematicsRobot(config_.geometry, f.wheel_speeds_mps);
  }
  if (fb.current) f.currents_a = toVector(*fb.current, config_.current_full_scale_a / kSpeedFullScale);
  if (fb.pwm) f.pwm_fraction = toVector(*fb.pwm, 1.0 / kSpeedFullScale);
  if (fb.power_stage_errors) status_.power_stage_errors = fb.power_stage_errors;
  if (fb.supply_ticks) {
    status_.battery_voltage =
        supplyTicksToVolt(*fb.supply_ticks, config_.supply_ticks_per_volt, config_.supply_offset_v);
  }
  if (fb.temperature) status_.winding_temperatures_c = toVector(*fb.temperature, 1.0);
  if (fb.cutout_flags) {
    status_.cutout_flags = fb.cutout_flags;
    for (int i = 0; i < 3; ++i) status_.thermal_cutout[i] = ((*fb.cutout_flags >> (2 - i)) & 1) != 0;
  }
  // The V of this line describes the interval since the previous measurement (backward
  // rectangle): wheels measured now have been turning at about this speed since then.
  if (last_measured_at_ && f.measured_at > *last_measured_at_ && f.has_velocity) {
    const Nanos gap = f.measured_at - *last_measured_at_;
    f.interval = gap;
    const double dt = toSeconds(std::min(gap, config_.odometry_max_interval));
    f.increment = poseIncrement(f.robot_velocity, dt);
    odometry_acc_ = odometry_acc_.compose(f.increment);
    odometry_acc_interval_ += gap;
  }
  if (f.has_velocity) last_measured_at_ = f.measured_at;
  ++new_feedback_;
  latest_ = std::move(f);
}

void Driver::expireTimeouts(Nanos now) {
  while (!pending_.empty()) {
    const Pending& head = pending_.front();
    const Nanos limit = head.purpose == Purpose::kPing ? config_.ping_timeout : config_.answer_timeout;
    if (now - head.sent_at <= limit) break;
    const Purpose purpose = head.purpose;
    const std::string keyword(keywordOf(head.command));
    pending_.pop_front();
    ++status_.counters.unanswered;
    ++consecutive_unanswered_;
    if ((purpose == Purpose::kInit || purpose == Purpose::kOptionalInit) &&
        status_.state == DriverState::kConfiguring) {
      ++status_.counters.init_failures;
      status_.last_error = "no answer to " + keyword + " during init";
      startPinging(now);
      return;
    }
  }
}

// ---- initialisation ----------------------------------------------------------------------

void Driver::buildInitSequence() {
  init_queue_.clear();
  const auto add = [&](Command c, Purpose p = Purpose::kInit) { init_queue_.emplace_back(std::move(c), p); };
  add(SetMode{config_.control_mode});
  add(SetSendLevel{config_.send_level});
  const int max_raw = currentLimitRaw(config_.current_max_ma);
  const int nom_raw = std::min(currentLimitRaw(config_.current_nominal_ma), max_raw);
  for (int m = 1; m <= kMotorCount; ++m) {
    const PidGains& g = config_.gains[static_cast<std::size_t>(m - 1)];
    add(SetEncoder{m, config_.units.sencoPulses(), static_cast<int>(std::lround(config_.units.max_motor_rpm)),
                   config_.senco_distance >= 0 ? config_.senco_distance : config_.units.sencoDistance()});
    add(SetVelocityGains{m, g.kp, g.ki, g.kd});
    add(SetCurrentLimits{m, max_raw, nom_raw});
    if (config_.send_thermal_config) {
      SetThermalModel tm = config_.thermal_model;
      tm.motor = m;
      SetThermalSwitch ts = config_.thermal_switch;
      ts.motor = m;
      add(tm, Purpose::kOptionalInit);
      add(ts, Purpose::kOptionalInit);
    }
  }
  status_.watchdog_active = false;
  if (config_.watchdog_10ms > 0) add(SetWatchdog{config_.watchdog_10ms}, Purpose::kOptionalInit);
  add(SetPort1{0});
}

void Driver::advanceInit(Nanos now) {
  if (status_.state == DriverState::kPinging) {
    const bool ping_pending = std::any_of(pending_.begin(), pending_.end(),
                                          [](const Pending& p) { return p.purpose == Purpose::kPing; });
    if (ping_pending) return;
    if (pings_sent_ >= config_.ping_tries) {
      initFailed(now, "no OK to " + std::to_string(config_.ping_tries) + " SMODE pings on " +
                          port_->name());
      return;
    }
    ++pings_sent_;
    send(SetMode{config_.control_mode}, Purpose::kPing, now);
    return;
  }
  if (status_.state != DriverState::kConfiguring) return;
  // Stop-and-wait: the board's receive buffer is small and it answers every line.
  while (status_.state == DriverState::kConfiguring) {
    const bool init_pending = std::any_of(pending_.begin(), pending_.end(), [](const Pending& p) {
      return p.purpose == Purpose::kInit || p.purpose == Purpose::kOptionalInit;
    });
    if (init_pending) return;
    if (init_queue_.empty()) {
      status_.state = DriverState::kRunning;
      if (ever_running_) ++status_.counters.reinits;
      ever_running_ = true;
      backoff_ = config_.reconnect_backoff_min;
      consecutive_mismatches_ = 0;
      last_measured_at_.reset();
      next_poll_ = now;
      return;
    }
    auto [command, purpose] = init_queue_.front();
    init_queue_.pop_front();
    if (!send(command, purpose, now)) return;
  }
}

void Driver::pollStatus(Nanos now) {
  if (status_.state != DriverState::kRunning || config_.status_poll_interval <= Nanos(0)) return;
  if (now < next_poll_) return;
  next_poll_ = now + config_.status_poll_interval;
  if (!send(GetMode{}, Purpose::kPoll, now)) return;
  const bool has_supply = latest_ && latest_->raw.supply_ticks;
  const bool has_temperature = latest_ && latest_->raw.temperature;
  if (!has_supply && !send(GetSupplyVoltage{}, Purpose::kPoll, now)) return;
  if (!has_temperature) send(GetWindingTemperatures{}, Purpose::kPoll, now);
}

void Driver::startPinging(Nanos now) {
  (void)now;
  pending_.clear();
  init_queue_.clear();
  assembler_.clear();
  if (port_->isOpen()) status_.counters.bytes_discarded += port_->flushInput();
  kicker_.end();
  pings_sent_ = 0;
  consecutive_unanswered_ = 0;
  consecutive_mismatches_ = 0;
  status_.state = DriverState::kPinging;
}

void Driver::reinitialize(Nanos now, const std::string& reason) {
  status_.last_error = reason;
  startPinging(now);
}

void Driver::tryOpen(Nanos now) {
  ++status_.counters.open_attempts;
  try {
    port_->open();
  } catch (const std::system_error& e) {
    status_.last_error = e.what();
    status_.port_open = false;
    next_open_ = now + backoff_;
    backoff_ = std::min(backoff_ * 2, config_.reconnect_backoff_max);
    return;
  }
  status_.port_open = true;
  startPinging(now);
  advanceInit(now);
}

void Driver::portLost(Nanos now, const std::string& reason) {
  ++status_.counters.port_errors;
  kicker_.end();
  disconnect(now, reason);
}

void Driver::initFailed(Nanos now, const std::string& reason) {
  ++status_.counters.init_failures;
  disconnect(now, reason);
}

void Driver::disconnect(Nanos now, const std::string& reason) {
  status_.last_error = reason;
  port_->close();
  status_.port_open = false;
  pending_.clear();
  init_queue_.clear();
  assembler_.clear();
  status_.state = DriverState::kDisconnected;
  next_open_ = now + backoff_;
  backoff_ = std::min(backoff_ * 2, config_.reconnect_backoff_max);
}

void Driver::updateKickerReady(Nanos now) {
  status_.kicker_ready = status_.state == DriverState::kRunning && kicker_.ready(now);
}

std::optional<Nanos> Driver::nextDeadline() const {
  std::optional<Nanos> t;
  const auto take = [&](Nanos candidate) {
    if (!t || candidate < *t) t = candidate;
  };
  if (status_.state == DriverState::kDisconnected) {
    take(next_open_);
    return t;
  }
  if (const auto end = kicker_.pulseEnd()) take(*end);
  if (!pending_.empty()) {
    const Pending& head = pending_.front();
    take(head.sent_at + (head.purpose == Purpose::kPing ? config_.ping_timeout : config_.answer_timeout) +
         Nanos(1));
  }
  if (status_.state == DriverState::kRunning && config_.status_poll_interval > Nanos(0)) take(next_poll_);
  return t;
}

void Driver::close() {
  if (port_->isOpen()) {
    try {
      std::string lines;
      if (kicker_.pulseActive()) lines += encodeCommand(SetPort1{0});
      lines += encodeCommand(SetVelocity{});
      port_->write(lines, config_.write_timeout);
      status_.counters.commands_sent += kicker_.pulseActive() ? 2 : 1;
      status_.counters.bytes_sent += lines.size();
      last_setpoints_ = {0, 0, 0};
    } catch (const std::system_error& e) {
      status_.last_error = e.what();
    }
    port_->close();
  }
  kicker_.end();
  pending_.clear();
  init_queue_.clear();
  assembler_.clear();
  status_.port_open = false;
  status_.state = DriverState::kDisconnected;
  status_.kicker_ready = false;
}

}  // namespace omni::hw::tmc200

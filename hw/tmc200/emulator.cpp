#include "tmc200/emulator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <type_traits>

namespace omni::hw::tmc200 {
namespace {

using std::chrono::duration;
using std::chrono::nanoseconds;

constexpr std::size_t kHistory = 256;

void requireProbability(const char* field, double p) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument(std::string("FaultConfig: ") + field + " must be in [0, 1], got " +
                                std::to_string(p));
  }
}

int roundClamp(double v, int lo, int hi) {
  if (!std::isfinite(v)) return 0;
  return static_cast<int>(std::lround(std::clamp(v, double(lo), double(hi))));
}

}  // namespace

void FaultConfig::validate() const {
  requireProbability("drop_answer", drop_answer);
  requireProbability("garble_byte", garble_byte);
  requireProbability("reset", reset);
  requireProbability("delay", delay);
  if (delay_time < nanoseconds(0) || delay_time > std::chrono::seconds(10)) {
    throw std::invalid_argument("FaultConfig: delay_time must be in 0..10 s");
  }
}

void EmulatorConfig::validate() const {
  motor.validate();
  battery.validate();
  faults.validate();
  if (!(current_full_scale_a > 0.0 && current_full_scale_a <= 1000.0)) {
    throw std::invalid_argument("EmulatorConfig: current_full_scale_a must be in (0, 1000]");
  }
  if (!(supply_ticks_per_volt > 0.0 && supply_ticks_per_volt <= 10000.0) || !std::isfinite(supply_offset_v)) {
    throw std::invalid_argument("EmulatorConfig: supply_ticks_per_volt must be in (0, 10000], "
                                "supply_offset_v finite");
  }
  for (int m : {mode_pwm, mode_pwm_limited, mode_velocity}) {
    if (m < 0 || m > 9) throw std::invalid_argument("EmulatorConfig: mode numbers must be 0..9");
  }
  if (mode_pwm == mode_pwm_limited || mode_pwm == mode_velocity || mode_pwm_limited == mode_velocity) {
    throw std::invalid_argument("EmulatorConfig: mode_pwm, mode_pwm_limited and mode_velocity must differ");
  }
  if (power_on_mode != mode_pwm && power_on_mode != mode_pwm_limited && power_on_mode != mode_velocity) {
    throw std::invalid_argument("EmulatorConfig: power_on_mode must be one of the three mode numbers");
  }
  if (power_on_send_level < 0 || power_on_send_level > 5) {
    throw std::invalid_argument("EmulatorConfig: power_on_send_level must be 0..5");
  }
  if (line_end != "\n" && line_end != "\r\n" && line_end != "\n\r") {
    throw std::invalid_argument("EmulatorConfig: line_end must be \"\\n\", \"\\r\\n\" or \"\\n\\r\"");
  }
  if (reset_silence < nanoseconds(0) || reset_silence > std::chrono::seconds(10)) {
    throw std::invalid_argument("EmulatorConfig: reset_silence must be in 0..10 s");
  }
  if (physics_step < std::chrono::microseconds(10) || physics_step > std::chrono::milliseconds(20)) {
    throw std::invalid_argument("EmulatorConfig: physics_step must be in 10 us..20 ms");
  }
}

Tmc200Emulator::Tmc200Emulator(EmulatorConfig config)
    : config_((config.validate(), std::move(config))),
      rng_(config_.faults.seed),
      battery_(config_.battery),
      motors_{DcMotor(config_.motor), DcMotor(config_.motor), DcMotor(config_.motor)} {
  for (auto& t : thermal_) t = WindingThermal(27.0);
  powerOn();
}

void Tmc200Emulator::powerOn() {
  mode_ = config_.power_on_mode;
  send_level_ = config_.power_on_send_level;
  for (int i = 0; i < kMotorCount; ++i) {
    MotorConfig& m = motor_config_[static_cast<std::size_t>(i)];
    m = MotorConfig{};
    m.encoder = SetEncoder{i + 1, 0, 0, 0};
    m.gains = SetVelocityGains{i + 1, 0, 0, 0};
    m.limits = SetCurrentLimits{i + 1, kSpeedFullScale, kSpeedFullScale};
    m.thermal = SetThermalModel{i + 1, 27, 2, 16};
    m.thermal_switch = SetThermalSwitch{i + 1, 155, 50};
    channels_[static_cast<std::size_t>(i)].setpoint = 0;
    pids_[static_cast<std::size_t>(i)].reset();
  }
  encoder_steps_ = {0, 0, 0};
  watchdog_ticks_ = 0;
  watchdog_stopped_ = false;
  setPort1(0);
  counter_ = 0;
  last_setpoint_.reset();
  lines_.clear();
  outbox_.clear();
}

void Tmc200Emulator::reset() {
  ++counters_.resets;
  powerOn();
  silent_until_ = now_ + config_.reset_silence;
}

void Tmc200Emulator::setExternalTorque(int motor, double torque_nm) {
  if (motor < 0 || motor > 2 || !std::isfinite(torque_nm)) {
    throw std::invalid_argument("Tmc200Emulator::setExternalTorque: motor must be 0..2 and the "
                                "torque finite");
  }
  channels_[static_cast<std::size_t>(motor)].external_torque = torque_nm;
}

std::vector<KickEvent> Tmc200Emulator::takeKickEvents() {
  std::vector<KickEvent> out;
  out.swap(kick_events_);
  return out;
}

std::array<double, 3> Tmc200Emulator::wheelSpeeds() const {
  return {channels_[0].wheel_speed_mps, channels_[1].wheel_speed_mps, channels_[2].wheel_speed_mps};
}

bool Tmc200Emulator::configured() const {
  return std::all_of(motor_config_.begin(), motor_config_.end(),
                     [](const MotorConfig& m) { return m.encoder.max_rpm > 0; });
}

// ---- the serial side ---------------------------------------------------------------------

void Tmc200Emulator::receive(std::string_view bytes) {
  lines_.feed(bytes);
  while (auto line = lines_.nextLine()) receiveLine(*line);
}

void Tmc200Emulator::receiveLine(std::string_view line) {
  ++counters_.lines_received;
  received_lines_.emplace_back(line);
  if (received_lines_.size() > kHistory) received_lines_.pop_front();
  if (rebooting()) {
    ++counters_.lines_ignored;
    return;
  }
  ParseResult<Command> parsed = parseCommand(line);
  if (std::holds_alternative<ParseError>(parsed)) {
    answer(ErrAnswer{});
    return;
  }
  ++counters_.commands;
  last_command_ = now_;
  if (config_.faults.reset > 0.0 && std::bernoulli_distribution(config_.faults.reset)(rng_)) {
    reset();
    return;
  }
  execute(std::get<Command>(parsed));
}

std::string Tmc200Emulator::takeOutput() {
  std::string out;
  while (!outbox_.empty() && outbox_.front().release <= now_) {
    out += outbox_.front().bytes;
    outbox_.pop_front();
    ++counters_.answers_sent;
  }
  return out;
}

void Tmc200Emulator::answer(const Answer& a) {
  if (std::holds_alternative<ErrAnswer>(a)) ++counters_.err_answers;
  std::string body = encodeAnswer(a);
  bool drop = false, garble = false, delay = false, framing = false;
  if (!forced_faults_.empty()) {
    const Fault f = forced_faults_.front();
    forced_faults_.pop_front();
    drop = f == Fault::kDropAnswer;
    garble = framing = f == Fault::kGarbleAnswer;
    delay = f == Fault::kDelayAnswer;
  } else {
    const FaultConfig& fc = config_.faults;
    const auto draw = [&](double p) { return p > 0.0 && std::bernoulli_distribution(p)(rng_); };
    drop = draw(fc.drop_answer);
    garble = !drop && draw(fc.garble_byte);
    delay = !drop && draw(fc.delay);
  }
  if (drop) {
    ++counters_.answers_dropped;
    return;
  }
  if (garble && !body.empty()) {
    ++counters_.answers_garbled;
    const std::size_t pos = std::uniform_int_distribution<std::size_t>(0, body.size() - 1)(rng_);
    char c;
    do {
      const int b = std::uniform_int_distribution<int>(0, 255)(rng_);
      c = static_cast<char>(framing ? (b | 0x80) : b);
    } while (c == '\r' || c == '\n' || c == body[pos]);
    body[pos] = c;
  }
  nanoseconds release = now_;
  if (delay) {
    ++counters_.answers_delayed;
    release += config_.faults.delay_time;
  }
  // A serial line keeps order: nothing overtakes a delayed answer.
  if (!outbox_.empty()) release = std::max(release, outbox_.back().release);
  outbox_.push_back(Outgoing{release, body + config_.line_end});
}

double Tmc200Emulator::speedUnitsPerRadPerS(int motor) const {
  const int rpm = motor_config_[static_cast<std::size_t>(motor)].encoder.max_rpm;
  const double scale_rpm = rpm > 0 ? rpm : config_.mechanics.max_motor_rpm;
  return 60.0 / (2.0 * std::numbers::pi) / scale_rpm * kSpeedFullScale;
}

FeedbackAnswer Tmc200Emulator::feedback() {
  FeedbackAnswer fb;
  std::array<int, 3> v{}, c{}, o{}, d{}, t{};
  for (std::size_t i = 0; i < 3; ++i) {
    const MotorChannel& ch = channels_[i];
    v[i] = roundClamp(ch.speed_units, -4 * kSpeedFullScale, 4 * kSpeedFullScale);
    c[i] = roundClamp(ch.current_a / config_.current_full_scale_a * kSpeedFullScale,
                      -4 * kSpeedFullScale, 4 * kSpeedFullScale);
    o[i] = roundClamp(ch.pwm * kSpeedFullScale, -kSpeedFullScale, kSpeedFullScale);
    const double whole = std::trunc(encoder_steps_[i]);
    d[i] = roundClamp(whole, -99999, 99999);
    encoder_steps_[i] -= whole;
    t[i] = roundClamp(ch.temperature_c, -99, 999);
  }
  if (send_level_ >= 1) fb.velocity = v;
  if (send_level_ >= 2) fb.current = c;
  if (send_level_ >= 3) {
    fb.counter = counter_;
    const double ms = last_setpoint_ ? duration<double, std::milli>(now_ - *last_setpoint_).count() : 0.0;
    fb.cycle_time = roundClamp(ms, 0, 65535);
  }
  if (send_level_ >= 4) fb.distance = {d[0], d[1], d[2]};
  if (send_level_ >= 5) {
    fb.pwm = o;
    fb.power_stage_errors = power_stage_errors_;
    fb.supply_ticks = voltToSupplyTicks(battery_.voltage(), config_.supply_ticks_per_volt,
                                        config_.supply_offset_v);
  }
  if (config_.report_thermal) {
    fb.temperature = t;
    fb.cutout_flags = (channels_[0].thermal_cutout ? 4 : 0) | (channels_[1].thermal_cutout ? 2 : 0) |
                      (channels_[2].thermal_cutout ? 1 : 0);
  }
  counter_ = (counter_ + 1) % 256;
  return fb;
}

void Tmc200Emulator::setPort1(int value) {
  const bool was_firing = (port1_ & 1) != 0, firing = (value & 1) != 0;
  const nanoseconds edge = config_.port_edge_clock ? config_.port_edge_clock(now_) : now_;
  if (!was_firing && firing) {
    kick_start_ = edge;
    kick_high_ = (value & 2) != 0;
  } else if (was_firing && !firing && kick_start_) {
    kick_events_.push_back(KickEvent{*kick_start_, std::max(nanoseconds(0), edge - *kick_start_), kick_high_});
    kick_start_.reset();
  }
  port1_ = value;
}

void Tmc200Emulator::execute(const Command& command) {
  const auto motor = [&](int m) -> MotorConfig& { return motor_config_[static_cast<std::size_t>(m - 1)]; };
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, SetMode>) {
          if (c.mode != config_.mode_pwm && c.mode != config_.mode_pwm_limited &&
              c.mode != config_.mode_velocity) {
            return answer(ErrAnswer{});
          }
          if (c.mode != mode_) {
            for (auto& p : pids_) p.reset();
          }
          mode_ = c.mode;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, GetMode>) {
          return answer(ModeAnswer{mode_});
        } else if constexpr (std::is_same_v<T, SetSendLevel>) {
          send_level_ = c.level;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, SetVelocity>) {
          ++counters_.setpoints;
          for (std::size_t i = 0; i < 3; ++i) channels_[i].setpoint = c.setpoints[i];
          watchdog_stopped_ = false;
          if (send_level_ == 0) {
            answer(OkAnswer{});
          } else {
            answer(feedback());
          }
          last_setpoint_ = now_;
        } else if constexpr (std::is_same_v<T, SetEncoder>) {
          motor(c.motor).encoder = c;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, GetEncoder>) {
          const SetEncoder& e = motor(c.motor).encoder;
          return answer(EncoderAnswer{c.motor, e.pulses2, e.max_rpm, e.distance_per_step});
        } else if constexpr (std::is_same_v<T, SetVelocityGains>) {
          motor(c.motor).gains = c;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, GetVelocityGains>) {
          const SetVelocityGains& g = motor(c.motor).gains;
          return answer(GainsAnswer{c.motor, g.kp, g.ki, g.kd});
        } else if constexpr (std::is_same_v<T, SetCurrentLimits>) {
          motor(c.motor).limits = c;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, SetThermalModel>) {
          motor(c.motor).thermal = c;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, SetThermalSwitch>) {
          motor(c.motor).thermal_switch = c;
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, GetSupplyVoltage>) {
          return answer(SupplyAnswer{voltToSupplyTicks(battery_.voltage(), config_.supply_ticks_per_volt,
                                                       config_.supply_offset_v)});
        } else if constexpr (std::is_same_v<T, GetWindingTemperatures>) {
          TemperatureAnswer t;
          for (std::size_t i = 0; i < 3; ++i) t.celsius[i] = roundClamp(channels_[i].temperature_c, -99, 999);
          return answer(t);
        } else if constexpr (std::is_same_v<T, SetPort1>) {
          setPort1(c.value);
          return answer(OkAnswer{});
        } else if constexpr (std::is_same_v<T, SetWatchdog>) {
          watchdog_ticks_ = c.ticks_10ms;
          return answer(OkAnswer{});
        } else {
          static_assert(std::is_same_v<T, ResetBoard>);
          reset();
        }
      },
      command);
}

// ---- physics -----------------------------------------------------------------------------

void Tmc200Emulator::advance(nanoseconds dt) {
  if (dt < nanoseconds(0)) throw std::invalid_argument("Tmc200Emulator::advance: dt must be >= 0");
  while (dt > nanoseconds(0)) {
    const nanoseconds step = std::min(dt, config_.physics_step);
    now_ += step;
    physicsStep(duration<double>(step).count());
    dt -= step;
  }
}

void Tmc200Emulator::physicsStep(double dt) {
  const double supply = battery_.voltage();
  if (watchdog_ticks_ > 0 && !watchdog_stopped_ &&
      now_ - last_command_ > std::chrono::milliseconds(10) * watchdog_ticks_) {
    watchdog_stopped_ = true;
    ++counters_.watchdog_trips;
    for (std::size_t i = 0; i < 3; ++i) {
      channels_[i].setpoint = 0;
      pids_[i].reset();
    }
  }
  const WheelUnits& mech = config_.mechanics;
  const double radius = mech.wheel_diameter_m / 2.0;
  for (std::size_t i = 0; i < 3; ++i) {
    MotorChannel& ch = channels_[i];
    const MotorConfig& cfg = motor_config_[i];
    const double t = ch.temperature_c;
    if (t >= cfg.thermal_switch.off_above_c) ch.thermal_cutout = true;
    if (ch.thermal_cutout && t < cfg.thermal_switch.on_below_c) ch.thermal_cutout = false;
    ch.enabled = !watchdog_stopped_ && !ch.thermal_cutout && !rebooting() &&
                 (mode_ != config_.mode_velocity || cfg.encoder.max_rpm > 0);
    if (!ch.enabled) pids_[i].reset();
  }
  if (config_.wheel_hook) {
    WheelHookInput in;
    in.dt = dt;
    in.mode = mode_;
    in.supply_v = supply;
    for (std::size_t i = 0; i < 3; ++i) {
      in.setpoint_units[i] = channels_[i].setpoint;
      in.enabled[i] = channels_[i].enabled;
      const double omega = channels_[i].setpoint / speedUnitsPerRadPerS(static_cast<int>(i));
      in.setpoint_mps[i] = mode_ == config_.mode_velocity && in.enabled[i] ? omega / mech.gear_ratio * radius : 0.0;
    }
    const WheelHookOutput out = config_.wheel_hook(in);
    for (std::size_t i = 0; i < 3; ++i) {
      motors_[i].impose(out.wheel_speed_mps[i] / radius * mech.gear_ratio, out.motor_current_a[i], supply);
    }
  } else {
    for (std::size_t i = 0; i < 3; ++i) {
      MotorChannel& ch = channels_[i];
      const MotorConfig& cfg = motor_config_[i];
      DcMotor& m = motors_[i];
      if (!ch.enabled) {
        // Watchdog: duty 0, the bridge shorts the motor and brakes it. Otherwise (thermal
        // cut-out, rebooting, unconfigured) the stage is off and the motor coasts, cold.
        if (watchdog_stopped_ && !ch.thermal_cutout) {
          m.step(0.0, supply, 0.0, ch.external_torque, dt);
        } else {
          m.coast(ch.external_torque, dt);
        }
        continue;
      }
      const double limit_a = cfg.limits.max_raw / double(kSpeedFullScale) * config_.current_full_scale_a;
      if (mode_ == config_.mode_velocity) {
        const double speed = m.omega() * speedUnitsPerRadPerS(static_cast<int>(i));
        const double pwm = pids_[i].step(ch.setpoint - speed, cfg.gains.kp, cfg.gains.ki, cfg.gains.kd, dt);
        m.step(pwm / kSpeedFullScale, supply, limit_a, ch.external_torque, dt);
      } else {
        m.step(ch.setpoint / double(kSpeedFullScale), supply, mode_ == config_.mode_pwm_limited ? limit_a : 0.0,
               ch.external_torque, dt);
      }
    }
  }
  double supply_current = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    MotorChannel& ch = channels_[i];
    const MotorConfig& cfg = motor_config_[i];
    const DcMotor& m = motors_[i];
    ch.speed_units = m.omega() * speedUnitsPerRadPerS(static_cast<int>(i));
    ch.wheel_speed_mps = m.omega() / mech.gear_ratio * radius;
    ch.current_a = m.current();
    ch.pwm = m.duty();
    encoder_steps_[i] += m.omega() * dt / (2.0 * std::numbers::pi) * cfg.encoder.pulses2;
    const double loss = m.current() * m.current() * config_.motor.resistance;
    thermal_[i].step(loss, cfg.thermal.tw, cfg.thermal.ktn, cfg.thermal.ktz, dt);
    ch.temperature_c = thermal_[i].temperature();
    if (supply > 0.0) supply_current += m.supplyPower(supply) / supply;
  }
  battery_.draw(supply_current, dt);
}

}  // namespace omni::hw::tmc200

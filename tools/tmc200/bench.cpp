#include "bench.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "tmc200/serial_port.hpp"

namespace omni::tools::tmc200 {
namespace {

using hw::tmc200::DriverState;
using hw::tmc200::Nanos;

template <class V>
nlohmann::json vec3(const V& v) {
  return nlohmann::json::array({v(0), v(1), v(2)});
}

template <class T>
nlohmann::json optionalJson(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::ordered_json feedbackJson(const hw::tmc200::Feedback& f, double t_s) {
  nlohmann::ordered_json j;
  j["t_s"] = t_s;
  j["seq"] = f.sequence;
  j["wheel_speeds_mps"] = f.has_velocity ? vec3(f.wheel_speeds_mps) : nlohmann::json(nullptr);
  j["robot_velocity"] = f.has_velocity ? vec3(f.robot_velocity) : nlohmann::json(nullptr);
  j["currents_a"] = f.currents_a ? vec3(*f.currents_a) : nlohmann::json(nullptr);
  j["pwm"] = f.pwm_fraction ? vec3(*f.pwm_fraction) : nlohmann::json(nullptr);
  j["counter"] = optionalJson(f.raw.counter);
  j["cycle_time"] = optionalJson(f.raw.cycle_time);
  j["distance"] = f.raw.distance;
  j["power_stage_errors"] = optionalJson(f.raw.power_stage_errors);
  j["supply_ticks"] = optionalJson(f.raw.supply_ticks);
  j["temperatures_c"] = optionalJson(f.raw.temperature);
  j["cutout_flags"] = optionalJson(f.raw.cutout_flags);
  j["odometry_increment"] = {{"x", f.increment.x}, {"y", f.increment.y}, {"theta", f.increment.theta}};
  j["interval_s"] = std::chrono::duration<double>(f.interval).count();
  return j;
}

nlohmann::ordered_json statusJson(const Driver& driver) {
  const auto& s = driver.status();
  const auto& c = s.counters;
  nlohmann::ordered_json j;
  j["state"] = hw::tmc200::toString(s.state);
  j["port_open"] = s.port_open;
  j["battery_voltage_v"] = optionalJson(s.battery_voltage);
  j["winding_temperatures_c"] = s.winding_temperatures_c ? vec3(*s.winding_temperatures_c) : nlohmann::json(nullptr);
  j["power_stage_errors"] = optionalJson(s.power_stage_errors);
  j["cutout_flags"] = optionalJson(s.cutout_flags);
  j["thermal_cutout"] = s.thermal_cutout;
  j["board_mode"] = optionalJson(s.board_mode);
  j["watchdog_active"] = s.watchdog_active;
  j["kicker_ready"] = s.kicker_ready;
  j["board_error_flags"] = s.boardErrorFlags();
  j["last_error"] = s.last_error;
  j["counters"] = {{"commands_sent", c.commands_sent},     {"bytes_sent", c.bytes_sent},
                   {"bytes_received", c.bytes_received},   {"answers_matched", c.answers_matched},
                   {"feedback_lines", c.feedback_lines},   {"err_answers", c.err_answers},
                   {"garbled_lines", c.garbled_lines},     {"overlong_lines", c.overlong_lines},
                   {"unexpected_answers", c.unexpected_answers}, {"unanswered", c.unanswered},
                   {"level_mismatches", c.level_mismatches}, {"reinits", c.reinits},
                   {"init_failures", c.init_failures},     {"port_errors", c.port_errors},
                   {"open_attempts", c.open_attempts},     {"nonfinite_setpoints", c.nonfinite_setpoints},
                   {"clipped_setpoints", c.clipped_setpoints}, {"kicks", c.kicks},
                   {"kicks_rejected", c.kicks_rejected}};
  return j;
}

BenchSession::BenchSession(const std::string& port, DriverConfig config, double rate_hz)
    : start_(std::chrono::steady_clock::now()) {
  if (!(rate_hz >= 1.0 && rate_hz <= 200.0)) {
    throw std::invalid_argument("rate must be 1..200 Hz");
  }
  period_ = std::chrono::duration_cast<Nanos>(std::chrono::duration<double>(1.0 / rate_hz));
  driver_ = std::make_unique<Driver>(std::make_unique<hw::tmc200::SerialPort>(port), std::move(config));
}

Nanos BenchSession::now() const {
  return std::chrono::duration_cast<Nanos>(std::chrono::steady_clock::now() - start_);
}

double BenchSession::elapsed() const { return std::chrono::duration<double>(now()).count(); }

void BenchSession::waitUntil(Nanos t) {
  for (Nanos n = now(); n < t; n = now()) {
    Nanos until = t;
    if (const auto d = driver_->nextDeadline(); d && *d > n) until = std::min(until, *d);
    const auto wait = std::max(std::chrono::ceil<std::chrono::milliseconds>(until - n), std::chrono::milliseconds(0));
    // A closed port cannot be waited on: sleep instead of spinning until the reopen time.
    if (!driver_->waitReadable(wait) && !driver_->status().port_open) std::this_thread::sleep_for(wait);
    driver_->service(now());
  }
}

std::string BenchSession::initialize(std::chrono::milliseconds timeout) {
  const Nanos end = now() + timeout;
  next_cycle_ = now();
  while (now() < end) {
    driver_->cycle(now(), Eigen::Vector3d::Zero());
    const auto& s = driver_->status();
    if (s.state == DriverState::kRunning) {
      // That cycle already sent the first SV: the next one keeps the rate.
      next_cycle_ += period_;
      waitUntil(next_cycle_);
      return "";
    }
    if (s.counters.open_attempts == 1 && !s.port_open) return s.last_error;
    if (s.counters.init_failures > 0) return s.last_error;
    next_cycle_ += period_;
    waitUntil(next_cycle_);
  }
  const std::string last = driver_->status().last_error;
  return "board not initialised within " + std::to_string(timeout.count()) + " ms" +
         (last.empty() ? "" : " (" + last + ")");
}

void BenchSession::run(double seconds, const Eigen::Vector3d& wheel_speeds, int kick,
                       const std::function<void(const CycleResult&, double)>& on_cycle) {
  const Nanos end = now() + std::chrono::duration_cast<Nanos>(std::chrono::duration<double>(seconds));
  next_cycle_ = std::max(next_cycle_, now());
  bool first = true;
  while (now() < end) {
    const CycleResult r = driver_->cycle(now(), wheel_speeds, first ? kick : 0);
    first = false;
    if (on_cycle) on_cycle(r, elapsed());
    next_cycle_ += period_;
    waitUntil(next_cycle_);
  }
}

}  // namespace omni::tools::tmc200

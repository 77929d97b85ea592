#pragma once
// The bench tool's logic: a real-time loop around the TMC200 driver and the JSON it prints.
// main.cpp only parses the command line.

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "tmc200/driver.hpp"

namespace omni::tools::tmc200 {

using hw::tmc200::CycleResult;
using hw::tmc200::Driver;
using hw::tmc200::DriverConfig;

/// The JSON of one feedback line (wheel speeds, robot velocity, the raw groups decoded).
nlohmann::ordered_json feedbackJson(const hw::tmc200::Feedback& feedback, double t_s);
/// The JSON of the driver's status and counters.
nlohmann::ordered_json statusJson(const Driver& driver);

/// A driver on a serial port, cycled in real time at a fixed rate on the steady clock.
class BenchSession {
 public:
  /// Throws std::invalid_argument unless 1 ≤ rate ≤ 200 Hz (and for an invalid configuration).
  BenchSession(const std::string& port, DriverConfig config, double rate_hz);

  /// Cycles at rest until the driver runs. Returns "" on success, else the reason: the port
  /// cannot be opened, the board did not answer the pings, or `timeout` passed.
  std::string initialize(std::chrono::milliseconds timeout);
  /// Runs for `seconds` at the wheel speeds [m/s]; kicks in the first cycle if kick > 0;
  /// calls on_cycle after every cycle. Between cycles it waits on the port and services the
  /// driver (so answers are read and a kick pulse ends on time).
  void run(double seconds, const Eigen::Vector3d& wheel_speeds, int kick,
           const std::function<void(const CycleResult&, double t_s)>& on_cycle);
  /// Seconds since the session started.
  double elapsed() const;
  Driver& driver() { return *driver_; }

 private:
  hw::tmc200::Nanos now() const;
  void waitUntil(hw::tmc200::Nanos t);

  std::unique_ptr<Driver> driver_;
  hw::tmc200::Nanos period_;
  std::chrono::steady_clock::time_point start_;
  hw::tmc200::Nanos next_cycle_{0};
};

}  // namespace omni::tools::tmc200

#pragma once
// A driver and an emulated board on a real pseudo-terminal, stepped together in simulated
// time. Every exchange waits (poll with a timeout) until the bytes one side wrote have been
// read by the other, so each step is deterministic without sleeping.

#include <gtest/gtest.h>

#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include "tmc200/driver.hpp"
#include "tmc200/emulator_host.hpp"
#include "tmc200/serial_port.hpp"

namespace omni::hw::tmc200::testing {

using namespace std::chrono_literals;

/// A private directory under /tmp, removed at the end.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "omni-tmc200-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// Driver ↔ pty ↔ emulator, one clock for both.
class Rig {
 public:
  explicit Rig(DriverConfig driver_config = {}, EmulatorConfig emulator_config = {},
               EmulatorHostOptions host_options = {})
      : emulator_config_(std::move(emulator_config)),
        host_options_(std::move(host_options)),
        host_(std::make_unique<EmulatorHost>(emulator_config_, host_options_)),
        driver_(std::make_unique<SerialPort>(host_->path()), std::move(driver_config)) {}

  Driver& driver() { return driver_; }
  EmulatorHost& host() { return *host_; }
  Tmc200Emulator& board() { return host_->emulator(); }
  Nanos now() const { return now_; }

  /// Moves bytes both ways until each side has read everything the other wrote. False if
  /// that did not happen (a closed port, or a pty that stopped delivering).
  bool quiesce() {
    if (!host_) return false;
    for (int i = 0; i < 5000; ++i) {
      const DriverCounters& d = driver_.counters();
      const HostCounters& h = host_->counters();
      const bool host_behind = host_->isOpen() && h.bytes_read < d.bytes_sent - sent_base_;
      const bool driver_behind = d.bytes_received + d.bytes_discarded - received_base_ < h.bytes_written;
      if (!host_behind && !driver_behind) return true;
      if (host_behind) host_->service(500ms);
      if (driver_behind) {
        if (!driver_.waitReadable(500ms) && driver_.state() == DriverState::kDisconnected) return false;
        driver_.service(now_);
      }
    }
    return false;
  }

  /// One 20 ms control cycle: the driver sends, the board answers, both clocks move on.
  CycleResult cycle(const Eigen::Vector3d& wheel_speeds = Eigen::Vector3d::Zero(), int kick = 0) {
    CycleResult r = driver_.cycle(now_, wheel_speeds, kick);
    EXPECT_TRUE(quiesce() || !host_ || driver_.state() == DriverState::kDisconnected);
    advance(20ms);
    return r;
  }

  /// Both clocks move on by dt; answers that became due are delivered.
  void advance(Nanos dt) {
    if (host_) host_->advance(dt);
    now_ += dt;
    if (host_ && driver_.state() != DriverState::kDisconnected) quiesce();
  }

  /// Cycles at rest until the driver runs; false if it does not within max_cycles.
  bool runUntilRunning(int max_cycles = 100) {
    for (int i = 0; i < max_cycles; ++i) {
      if (driver_.state() == DriverState::kRunning) return true;
      cycle();
    }
    return driver_.state() == DriverState::kRunning;
  }

  /// Runs `seconds` of cycles at the given wheel speeds.
  void drive(const Eigen::Vector3d& wheel_speeds, double seconds) {
    const int n = static_cast<int>(seconds / 0.02 + 0.5);
    for (int i = 0; i < n; ++i) cycle(wheel_speeds);
  }

  /// Closes the emulated board's pty (the board "unplugged").
  void unplug() { host_.reset(); }
  /// A new board at the same path (needs a symlink_path in the host options).
  void plugIn() {
    // The new board has seen none of the bytes so far.
    sent_base_ = driver_.counters().bytes_sent;
    received_base_ = driver_.counters().bytes_received + driver_.counters().bytes_discarded;
    host_ = std::make_unique<EmulatorHost>(emulator_config_, host_options_);
    host_->advance(now_);
  }
  bool plugged() const { return host_ != nullptr; }

 private:
  EmulatorConfig emulator_config_;
  EmulatorHostOptions host_options_;
  std::unique_ptr<EmulatorHost> host_;
  Driver driver_;
  Nanos now_{0};
  std::uint64_t sent_base_ = 0;
  std::uint64_t received_base_ = 0;
};

}  // namespace omni::hw::tmc200::testing

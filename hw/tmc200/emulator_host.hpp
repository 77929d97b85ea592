#pragma once
// Puts a Tmc200Emulator behind a pseudo-terminal, so a driver (robot_server --port PATH, the
// bench tool, a test) talks to it exactly as to a board on /dev/ttyUSB0.
//
// Thread-free: the owner moves bytes with service() and simulated time with advance(); a
// standalone program calls runRealtime(). The host keeps its own descriptor of the slave
// open, so a client closing and reopening the port (a driver's reconnect) does not hang up
// the master, and sets the line raw before any client opens it (no echo of answers).

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "tmc200/emulator.hpp"

namespace omni::hw::tmc200 {

/// Where the pty appears.
struct EmulatorHostOptions {
  /// Also create this symlink to the slave (replacing a stale link, removed on close), for a
  /// stable path across restarts, e.g. /tmp/omni/robot1/tmc200. Empty: none.
  std::string symlink_path;
  /// Bytes kept for a client that does not read; beyond this the oldest output is dropped.
  std::size_t max_pending_output = 65536;
};

/// Counters of the pty side.
struct HostCounters {
  std::uint64_t bytes_read = 0;
  std::uint64_t bytes_written = 0;
  std::uint64_t bytes_dropped = 0;   ///< output nobody read within max_pending_output
};

/// A TMC200 emulator on a pty master.
class EmulatorHost {
 public:
  /// Opens the pty (posix_openpt) and creates the symlink. Throws std::system_error naming
  /// the step that failed, std::invalid_argument for an invalid emulator configuration.
  explicit EmulatorHost(EmulatorConfig config = {}, EmulatorHostOptions options = {});
  /// close().
  ~EmulatorHost();
  EmulatorHost(const EmulatorHost&) = delete;
  EmulatorHost& operator=(const EmulatorHost&) = delete;

  /// The path a client opens: the symlink if one was asked for, else /dev/pts/N.
  const std::string& path() const;
  /// The /dev/pts/N path.
  const std::string& slavePath() const { return slave_path_; }

  /// Waits up to `wait` for input, then moves every byte that is waiting: input into the
  /// emulator, its answers out. Returns the number of bytes read.
  std::size_t service(std::chrono::milliseconds wait);
  /// Advances the emulator's time by dt, then writes the answers that became due.
  void advance(std::chrono::nanoseconds dt);
  /// Runs in real time until keep_running() is false: service() with a wait of at most one
  /// physics step, advance() by the steady-clock time that passed.
  void runRealtime(const std::function<bool()>& keep_running);
  /// Closes the pty: a client sees a hang-up. The symlink is removed.
  void close();
  bool isOpen() const { return master_ >= 0; }

  Tmc200Emulator& emulator() { return emulator_; }
  const Tmc200Emulator& emulator() const { return emulator_; }
  const HostCounters& counters() const { return counters_; }
  /// Output bytes not yet accepted by the pty.
  std::size_t pendingOutput() const { return output_.size(); }

 private:
  void flushOutput();

  Tmc200Emulator emulator_;
  EmulatorHostOptions options_;
  int master_ = -1;
  int slave_keepalive_ = -1;
  std::string slave_path_;
  std::string output_;
  HostCounters counters_;
};

}  // namespace omni::hw::tmc200

#pragma once
// Clean shutdown on SIGINT and SIGTERM.
//
// A ShutdownSignal installs handlers for both signals. The handler only sets a flag and writes
// to an eventfd (both async-signal-safe); the main loop polls requested(), sleeps in waitFor(),
// or adds fd() to its own poll set. When the loop ends, main returns 0 and the destructors of
// the readers, writers and participants delete every DDS entity, so peers see the endpoints
// leave at once instead of after the discovery lease runs out. A second signal while the first
// is being handled ends the process immediately (exit status 128 + signal), so a stuck shutdown
// can still be interrupted.
//
//   int main() {
//     omni::dds::ShutdownSignal shutdown;
//     omni::dds::Participant participant(omni::dds::robotDomain(team, robot));
//     ...
//     while (!shutdown.waitFor(std::chrono::milliseconds(20))) { step(); }
//     return 0;
//   }

#include <chrono>

namespace omni::dds {

/// The process's SIGINT/SIGTERM latch. At most one may exist at a time (signal handlers are
/// process-wide); the constructor throws std::logic_error for a second one.
class ShutdownSignal {
 public:
  /// Installs the handlers; throws std::system_error when the eventfd or sigaction fails.
  ShutdownSignal();
  /// Restores the handlers that were installed before.
  ~ShutdownSignal();
  ShutdownSignal(const ShutdownSignal&) = delete;
  ShutdownSignal& operator=(const ShutdownSignal&) = delete;

  /// Whether SIGINT or SIGTERM arrived (or request() was called).
  bool requested() const noexcept;
  /// The signal that arrived, 0 if none (or if request() ended the process's run).
  int signalNumber() const noexcept;
  /// Sleeps until shutdown is requested or `timeout` passed; returns requested().
  bool waitFor(std::chrono::nanoseconds timeout) const;
  /// Sleeps until shutdown is requested.
  void wait() const;
  /// Requests shutdown from inside the program, as a signal would.
  void request() noexcept;
  /// An eventfd that becomes (and stays) readable once shutdown is requested, for poll/epoll.
  int fd() const noexcept;
};

}  // namespace omni::dds

#pragma once
// A process's statistics about itself, gathered as plain data: cycle-time statistics over a
// rolling window of the last N cycles, named counters (dropped and invalid messages, ...), and
// the last error with its time. A health publisher (common/dds, later) turns a HealthSnapshot
// into the system/health message (idl/health.idl); nothing here knows DDS.

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace omni::frame {

class Clock;

/// Counter names of the fields of idl/health.idl, so every process counts under the same names.
inline constexpr std::string_view kDroppedMessages = "dropped_messages";
inline constexpr std::string_view kInvalidMessages = "invalid_messages";
/// Counted by a lockstep service for every message whose time went back.
inline constexpr std::string_view kTimeRegressions = "time_regressions";

/// Cycle-time figures over the cycles in a window; all zero while it is empty.
struct CycleSummary {
  std::size_t cycles = 0;  ///< cycles in the window (at most its capacity)
  double mean_ns = 0.0;
  std::int64_t p99_ns = 0;  ///< nearest-rank 99th percentile
  std::int64_t max_ns = 0;
  std::size_t over_budget = 0;  ///< cycles in the window longer than the budget
};

/// The durations of the last `capacity` cycles (a ring buffer) and their summary.
class CycleWindow {
 public:
  /// Throws std::invalid_argument unless capacity >= 1.
  explicit CycleWindow(std::size_t capacity);

  /// Adds one cycle, dropping the oldest when full. Throws std::invalid_argument if negative.
  void add(std::int64_t duration_ns);
  /// Mean, p99, max and the count longer than `budget_ns` (no count when budget_ns <= 0).
  /// The p99 is the nearest-rank percentile: the smallest duration that at least 99 % of the
  /// window's cycles do not exceed, i.e. the ceil(0.99 n)-th smallest.
  CycleSummary summary(std::int64_t budget_ns = 0) const;

  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return ring_.size(); }
  /// Cycles added since construction, including those that left the window.
  std::uint64_t total() const noexcept { return total_; }

 private:
  std::vector<std::int64_t> ring_;
  std::size_t next_ = 0;
  std::size_t size_ = 0;
  std::uint64_t total_ = 0;
};

/// An error a process reported, with the time it happened [ns, the process's clock].
struct ErrorRecord {
  std::int64_t time_ns = 0;
  std::string message;
};

/// Everything a health report carries, at one moment.
struct HealthSnapshot {
  std::string process;
  std::int64_t stamp_ns = 0;
  CycleSummary cycle;
  std::uint64_t total_cycles = 0;
  std::int64_t cycle_budget_ns = 0;
  std::map<std::string, std::uint64_t, std::less<>> counters;  ///< since the process started
  std::map<std::string, double, std::less<>> values;  ///< latest figure per name (setValue)
  std::uint64_t error_count = 0;
  std::optional<ErrorRecord> last_error;

  /// A counter's value, 0 if it was never counted.
  std::uint64_t counter(std::string_view name) const;
};

/// Collects one process's health statistics. Thread-safe: DDS listener threads may count
/// dropped messages while the main loop records its cycles.
class HealthStats {
 public:
  /// `cycle_window` cycles in the rolling window (>= 1); `cycle_budget_ns` is the cycle's time
  /// budget (20 ms: one camera frame), 0 for none. Throws std::invalid_argument for a window of
  /// 0 or a negative budget.
  explicit HealthStats(std::string process, std::size_t cycle_window = 500,
                       std::int64_t cycle_budget_ns = 20'000'000);

  /// One cycle's duration [ns] (>= 0, else std::invalid_argument).
  void recordCycle(std::int64_t duration_ns);
  /// Adds `n` to the counter `name` (created at 0).
  void count(std::string_view name, std::uint64_t n = 1);
  /// Sets the figure `name` (e.g. a solve-time percentile); a non-finite value is ignored.
  void setValue(std::string_view name, double value);
  /// Remembers `message` as the last error, at `time_ns`, and counts it.
  void reportError(std::int64_t time_ns, std::string message);
  /// The current figures, stamped `now_ns`.
  HealthSnapshot snapshot(std::int64_t now_ns) const;

  const std::string& process() const noexcept { return process_; }

 private:
  std::string process_;
  std::int64_t budget_ns_;
  mutable std::mutex mutex_;
  CycleWindow cycles_;
  std::map<std::string, std::uint64_t, std::less<>> counters_;
  std::map<std::string, double, std::less<>> values_;
  std::uint64_t error_count_ = 0;
  std::optional<ErrorRecord> last_error_;
};

/// Measures one cycle from construction to destruction and records it in a HealthStats. Uses
/// the steady clock unless given a clock: in lockstep mode the service's clock is message time,
/// which says nothing about how long the computation took.
class CycleTimer {
 public:
  explicit CycleTimer(HealthStats& stats);
  CycleTimer(HealthStats& stats, const Clock& clock);
  ~CycleTimer();
  CycleTimer(const CycleTimer&) = delete;
  CycleTimer& operator=(const CycleTimer&) = delete;

 private:
  std::int64_t read() const;
  HealthStats& stats_;
  const Clock* clock_;
  std::int64_t start_ns_;
};

}  // namespace omni::frame

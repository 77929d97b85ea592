#pragma once
// Per-process logging: one spdlog logger writing to stderr, its lines tagged with the process
// name, team and robot, its level from the command line. Logs are quiet by default (warn) and
// precise on error. RateLimitedLog keeps a repeated warning down to one line per time window
// ("dropped 37 malformed messages in the last 5 s").

#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace spdlog {
class logger;
}

namespace omni::frame {

/// The levels of --log-level; Off silences the logger.
enum class LogLevel { Trace, Debug, Info, Warn, Error, Off };

/// "trace", "debug", "info", "warn", "error" or "off".
std::string_view toString(LogLevel level);
/// The level named `text` (the names above); nullopt for anything else.
std::optional<LogLevel> parseLogLevel(std::string_view text);

/// Who is logging: the process and, where it has them, its team and robot.
struct LogIdentity {
  std::string process;
  std::optional<int> team_slot;  ///< 0 or 1; none for processes of the whole field (field_sim)
  std::string team_name;         ///< shown next to the slot when not empty
  std::optional<int> robot;      ///< 1..8; none for team-level processes
};

/// The tag in every line: "[tactics team 0 (attempto) robot 2]", "[referee_bridge team 1]",
/// "[field_sim]".
std::string logTag(const LogIdentity& who);

/// Sets `logger`'s pattern ("[2024-05-01 12:00:00.123] [warning] [tactics team 0 robot 2]
/// text") and level, and makes it flush at warn and above.
void configureLogger(spdlog::logger& logger, const LogIdentity& who, LogLevel level);

/// The process's logger: stderr (coloured on a terminal), configured as above, registered as
/// spdlog's default logger so spdlog::warn(...) anywhere in the process writes through it.
std::shared_ptr<spdlog::logger> setupLogging(const LogIdentity& who, LogLevel level);

/// Logs a recurring event at most once per window: the first occurrence at once, later ones as
/// a count when a window has passed since the last line. The message is a pattern with one
/// "{}" for the count, e.g. "dropped {} malformed messages", which becomes
///   "dropped 1 malformed messages (repeats are summarised every 5 s)"
///   "dropped 37 malformed messages in the last 5 s (last: bad checksum)".
/// Time is passed in explicitly [ns, the service's clock], so the limiter works the same in
/// lockstep simulation and is tested without sleeping. Thread-safe.
class RateLimitedLog {
 public:
  /// Throws std::invalid_argument for a null logger, a window <= 0, or a pattern without
  /// exactly one "{}".
  RateLimitedLog(std::shared_ptr<spdlog::logger> logger, std::string pattern,
                 std::chrono::nanoseconds window, LogLevel level = LogLevel::Warn);

  /// Counts one occurrence at `now_ns`; `detail` (optional) says what this one was. Returns
  /// whether a line was logged.
  bool record(std::int64_t now_ns, std::string_view detail = {});
  /// Logs the occurrences counted but not yet logged if a window has passed since the last
  /// line (call it from the main loop, so a burst that stopped is still reported). Returns
  /// whether a line was logged.
  bool flush(std::int64_t now_ns);

  /// Occurrences counted since the last line.
  std::uint64_t pending() const;
  /// Occurrences counted in total.
  std::uint64_t total() const;

 private:
  bool emitLocked(std::int64_t now_ns);

  std::shared_ptr<spdlog::logger> logger_;
  std::string before_, after_;  // the pattern around "{}"
  std::int64_t window_ns_;
  LogLevel level_;
  mutable std::mutex mutex_;
  std::optional<std::int64_t> last_emit_ns_;
  std::uint64_t pending_ = 0;
  std::uint64_t total_ = 0;
  std::string last_detail_;
};

}  // namespace omni::frame

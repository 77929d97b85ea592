#pragma once
// The stack's time base in its two modes (DESIGN §4), behind one interface so service code is
// the same in both.
//
// - realtime (deployment): time passes by itself. RealtimeClock reads the monotonic clock, offset
//   once at construction to Unix time, so its readings are comparable with the stamp_ns of
//   messages from other robots (idl/basic_types.idl: realtime stamps are Unix time) and still
//   never jump when NTP steps the wall clock.
// - lockstep (simulation): time is whatever the received messages say. LockstepClock moves only
//   when a message time is observed and never goes back; an older stamp is a regression, counted
//   and reported, and leaves the clock where it was.
//
// Every service calls clock.observe(msg.stamp_ns) for each message it takes in and clock.now()
// for the time of its outputs; in realtime mode observe() does nothing.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>

namespace omni::frame {

/// A source of the current time: nanoseconds on the stack's time base (int64, like stamp_ns).
class Clock {
 public:
  virtual ~Clock() = default;
  /// The current time [ns]. Never smaller than an earlier reading of the same clock.
  virtual std::int64_t now() const = 0;
  /// Tells the clock the stamp of a message just received; only a message-driven clock uses it.
  virtual void observe(std::int64_t message_time_ns);
};

/// Deployment time: the monotonic (steady) clock, expressed as Unix time [ns].
class RealtimeClock final : public Clock {
 public:
  RealtimeClock();
  std::int64_t now() const override;

 private:
  std::int64_t offset_ns_;  ///< Unix time minus steady time, taken once
};

/// A message time that was older than the clock's time when it arrived.
struct TimeRegression {
  std::int64_t clock_ns;    ///< the clock's time, which it kept
  std::int64_t message_ns;  ///< the older stamp that was ignored
};

/// Simulation time: set from received messages, monotonic. Safe to use from several threads
/// (DDS listeners observe, the main loop reads).
class LockstepClock final : public Clock {
 public:
  /// The time before any message arrived [ns]; the simulation starts at 0.
  explicit LockstepClock(std::int64_t start_ns = 0);

  std::int64_t now() const override;
  /// Same as advanceTo; the result is dropped.
  void observe(std::int64_t message_time_ns) override;
  /// Moves the clock to `t_ns` if that is not earlier than now() and returns true; otherwise
  /// counts a regression, calls the regression handler and returns false (the clock stays).
  /// An equal time (several messages of one tick) is not a regression.
  bool advanceTo(std::int64_t t_ns);

  /// Whether any message time has been accepted yet.
  bool started() const noexcept;
  /// How many message times were older than the clock.
  std::uint64_t regressions() const noexcept;
  /// The latest of them.
  std::optional<TimeRegression> lastRegression() const;
  /// Called (outside the clock's lock) for every regression, e.g. to report it in the health
  /// statistics. Set it before messages arrive.
  void onRegression(std::function<void(const TimeRegression&)> handler);

 private:
  std::atomic<std::int64_t> now_ns_;
  std::atomic<bool> started_{false};
  std::atomic<std::uint64_t> regressions_{0};
  mutable std::mutex mutex_;  // guards last_ and handler_
  std::optional<TimeRegression> last_;
  std::function<void(const TimeRegression&)> handler_;
};

/// The two time modes of DESIGN §4, as the config key `time.mode` names them.
enum class TimeMode { Realtime, Lockstep };

/// "realtime" or "lockstep".
std::string_view toString(TimeMode mode);
/// The mode named `text`; throws std::invalid_argument for anything but realtime|lockstep.
TimeMode parseTimeMode(std::string_view text);
/// A RealtimeClock or a LockstepClock.
std::unique_ptr<Clock> makeClock(TimeMode mode);

}  // namespace omni::frame

#pragma once
// The receive-rate statistics of `omni-topic hz`: arrival times in, mean rate and interval
// statistics over a sliding time window out. Times are nanoseconds of any monotonic clock (the
// tool uses the steady clock at reception: a receive rate is a wall-clock quantity by nature).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace omni::tools::topic {

struct RateReport {
  double rate_hz = 0.0;  ///< 1 / mean interval
  double min_interval_s = 0.0;
  double max_interval_s = 0.0;
  double stddev_interval_s = 0.0;  ///< population standard deviation of the intervals
  std::size_t intervals = 0;       ///< intervals in the window (samples - 1)
};

class RateStats {
 public:
  /// Statistics over the arrivals of the last `window_ns` nanoseconds (> 0).
  explicit RateStats(std::int64_t window_ns);

  /// One sample arrived at `time_ns`; earlier times than the last one are taken as the last one.
  void add(std::int64_t time_ns);
  /// Whether a sample arrived since the last report().
  bool hasNewSamples() const { return new_samples_; }
  /// The statistics over (now_ns - window, now_ns]; nothing with fewer than two samples in it.
  /// Clears hasNewSamples().
  std::optional<RateReport> report(std::int64_t now_ns);

 private:
  std::int64_t window_ns_;
  std::deque<std::int64_t> arrivals_;
  bool new_samples_ = false;
};

/// The two lines `omni-topic hz` prints for a report (as ros2 topic hz does), without the final
/// newline: "average rate: 20.001\n\tmin: 0.049s max: 0.051s std dev: 0.00031s window: 40".
std::string formatReport(const RateReport& report);

}  // namespace omni::tools::topic

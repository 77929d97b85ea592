#include "rate_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace omni::tools::topic {

RateStats::RateStats(std::int64_t window_ns) : window_ns_(window_ns) {
  if (window_ns <= 0) {
    throw std::invalid_argument("the rate window must be positive");
  }
}

void RateStats::add(std::int64_t time_ns) {
  if (!arrivals_.empty()) {
    time_ns = std::max(time_ns, arrivals_.back());
  }
  arrivals_.push_back(time_ns);
  new_samples_ = true;
}

std::optional<RateReport> RateStats::report(std::int64_t now_ns) {
  new_samples_ = false;
  while (!arrivals_.empty() && arrivals_.front() <= now_ns - window_ns_) {
    arrivals_.pop_front();
  }
  if (arrivals_.size() < 2) {
    return std::nullopt;
  }
  RateReport r;
  r.intervals = arrivals_.size() - 1;
  const double span_s = static_cast<double>(arrivals_.back() - arrivals_.front()) * 1e-9;
  const double mean_s = span_s / static_cast<double>(r.intervals);
  double min_s = INFINITY;
  double max_s = 0.0;
  double square_sum = 0.0;
  for (std::size_t i = 1; i < arrivals_.size(); ++i) {
    const double d = static_cast<double>(arrivals_[i] - arrivals_[i - 1]) * 1e-9;
    min_s = std::min(min_s, d);
    max_s = std::max(max_s, d);
    square_sum += (d - mean_s) * (d - mean_s);
  }
  r.rate_hz = mean_s > 0.0 ? 1.0 / mean_s : INFINITY;
  r.min_interval_s = min_s;
  r.max_interval_s = max_s;
  r.stddev_interval_s = std::sqrt(square_sum / static_cast<double>(r.intervals));
  return r;
}

std::string formatReport(const RateReport& report) {
  char text[160];
  std::snprintf(text, sizeof text,
                "average rate: %.3f\n\tmin: %.3fs max: %.3fs std dev: %.5fs window: %zu",
                report.rate_hz, report.min_interval_s, report.max_interval_s,
                report.stddev_interval_s, report.intervals + 1);
  return text;
}

}  // namespace omni::tools::topic

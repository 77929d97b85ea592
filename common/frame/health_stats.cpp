#include "frame/health_stats.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <stdexcept>

#include "frame/clock.hpp"

namespace omni::frame {

CycleWindow::CycleWindow(std::size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("CycleWindow: capacity must be >= 1, got 0");
  ring_.assign(capacity, 0);
}

void CycleWindow::add(std::int64_t duration_ns) {
  if (duration_ns < 0) {
    throw std::invalid_argument("CycleWindow: a cycle duration must be >= 0 ns, got " +
                                std::to_string(duration_ns));
  }
  ring_[next_] = duration_ns;
  next_ = (next_ + 1) % ring_.size();
  size_ = std::min(size_ + 1, ring_.size());
  ++total_;
}

CycleSummary CycleWindow::summary(std::int64_t budget_ns) const {
  CycleSummary s;
  s.cycles = size_;
  if (size_ == 0) return s;
  // While the ring is not yet full, its filled part is [0, size_).
  std::vector<std::int64_t> values(ring_.begin(),
                                   ring_.begin() + static_cast<std::ptrdiff_t>(size_));
  double sum = 0.0;
  for (const std::int64_t v : values) {
    sum += static_cast<double>(v);
    s.max_ns = std::max(s.max_ns, v);
    if (budget_ns > 0 && v > budget_ns) ++s.over_budget;
  }
  s.mean_ns = sum / static_cast<double>(size_);
  const std::size_t rank = (99 * size_ + 99) / 100;  // ceil(0.99 n), 1-based
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(values.begin(), nth, values.end());
  s.p99_ns = *nth;
  return s;
}

std::uint64_t HealthSnapshot::counter(std::string_view name) const {
  const auto it = counters.find(name);
  return it == counters.end() ? 0 : it->second;
}

HealthStats::HealthStats(std::string process, std::size_t cycle_window,
                         std::int64_t cycle_budget_ns)
    : process_(std::move(process)), budget_ns_(cycle_budget_ns), cycles_(cycle_window) {
  if (cycle_budget_ns < 0) {
    throw std::invalid_argument("HealthStats: cycle_budget_ns must be >= 0, got " +
                                std::to_string(cycle_budget_ns));
  }
}

void HealthStats::recordCycle(std::int64_t duration_ns) {
  const std::lock_guard lock(mutex_);
  cycles_.add(duration_ns);
}

void HealthStats::count(std::string_view name, std::uint64_t n) {
  const std::lock_guard lock(mutex_);
  auto it = counters_.find(name);
  if (it == counters_.end()) it = counters_.emplace(std::string(name), 0).first;
  it->second += n;
}

void HealthStats::setValue(std::string_view name, double value) {
  if (!std::isfinite(value)) return;
  const std::lock_guard lock(mutex_);
  auto it = values_.find(name);
  if (it == values_.end()) it = values_.emplace(std::string(name), 0.0).first;
  it->second = value;
}

void HealthStats::reportError(std::int64_t time_ns, std::string message) {
  const std::lock_guard lock(mutex_);
  ++error_count_;
  last_error_ = ErrorRecord{time_ns, std::move(message)};
}

HealthSnapshot HealthStats::snapshot(std::int64_t now_ns) const {
  const std::lock_guard lock(mutex_);
  HealthSnapshot s;
  s.process = process_;
  s.stamp_ns = now_ns;
  s.cycle = cycles_.summary(budget_ns_);
  s.total_cycles = cycles_.total();
  s.cycle_budget_ns = budget_ns_;
  s.counters = counters_;
  s.values = values_;
  s.error_count = error_count_;
  s.last_error = last_error_;
  return s;
}

CycleTimer::CycleTimer(HealthStats& stats) : stats_(stats), clock_(nullptr), start_ns_(read()) {}

CycleTimer::CycleTimer(HealthStats& stats, const Clock& clock)
    : stats_(stats), clock_(&clock), start_ns_(read()) {}

CycleTimer::~CycleTimer() {
  // A clock that went back (it cannot, by contract) would record 0 rather than throw here.
  stats_.recordCycle(std::max<std::int64_t>(0, read() - start_ns_));
}

std::int64_t CycleTimer::read() const {
  if (clock_ != nullptr) return clock_->now();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace omni::frame

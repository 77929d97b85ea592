#include "frame/clock.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

namespace omni::frame {

namespace {

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::int64_t unixNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

void Clock::observe(std::int64_t /*message_time_ns*/) {}

RealtimeClock::RealtimeClock() : offset_ns_(unixNs() - steadyNs()) {}

std::int64_t RealtimeClock::now() const { return steadyNs() + offset_ns_; }

LockstepClock::LockstepClock(std::int64_t start_ns) : now_ns_(start_ns) {}

std::int64_t LockstepClock::now() const { return now_ns_.load(std::memory_order_acquire); }

void LockstepClock::observe(std::int64_t message_time_ns) { advanceTo(message_time_ns); }

bool LockstepClock::advanceTo(std::int64_t t_ns) {
  std::int64_t current = now_ns_.load(std::memory_order_acquire);
  // Compare-and-swap loop: concurrent observers can only push the time forward.
  while (t_ns >= current) {
    if (now_ns_.compare_exchange_weak(current, t_ns, std::memory_order_acq_rel)) {
      started_.store(true, std::memory_order_release);
      return true;
    }
  }
  const TimeRegression regression{current, t_ns};
  regressions_.fetch_add(1, std::memory_order_relaxed);
  std::function<void(const TimeRegression&)> handler;
  {
    const std::lock_guard lock(mutex_);
    last_ = regression;
    handler = handler_;
  }
  if (handler) handler(regression);
  return false;
}

bool LockstepClock::started() const noexcept { return started_.load(std::memory_order_acquire); }

std::uint64_t LockstepClock::regressions() const noexcept {
  return regressions_.load(std::memory_order_relaxed);
}

std::optional<TimeRegression> LockstepClock::lastRegression() const {
  const std::lock_guard lock(mutex_);
  return last_;
}

void LockstepClock::onRegression(std::function<void(const TimeRegression&)> handler) {
  const std::lock_guard lock(mutex_);
  handler_ = std::move(handler);
}

std::string_view toString(TimeMode mode) {
  return mode == TimeMode::Lockstep ? "lockstep" : "realtime";
}

TimeMode parseTimeMode(std::string_view text) {
  if (text == "realtime") return TimeMode::Realtime;
  if (text == "lockstep") return TimeMode::Lockstep;
  throw std::invalid_argument("time mode: expected realtime or lockstep, got '" +
                              std::string(text) + "'");
}

std::unique_ptr<Clock> makeClock(TimeMode mode) {
  if (mode == TimeMode::Lockstep) return std::make_unique<LockstepClock>();
  return std::make_unique<RealtimeClock>();
}

}  // namespace omni::frame

#include "referee_bridge/backoff.hpp"

#include <algorithm>
#include <stdexcept>

namespace omni::referee_bridge {

Backoff::Backoff(std::int64_t initial_ns, std::int64_t max_ns)
    : initial_ns_(initial_ns), max_ns_(max_ns), next_ns_(initial_ns) {
  if (initial_ns <= 0 || max_ns < initial_ns) {
    throw std::invalid_argument("Backoff: need 0 < initial <= max");
  }
}

std::int64_t Backoff::failed() {
  const std::int64_t delay = next_ns_;
  next_ns_ = std::min(max_ns_, next_ns_ > max_ns_ / 2 ? max_ns_ : next_ns_ * 2);
  return delay;
}

void Backoff::connected(std::int64_t now_ns) { connected_at_ns_ = now_ns; }

std::int64_t Backoff::lost(std::int64_t now_ns) {
  if (now_ns - connected_at_ns_ >= max_ns_) next_ns_ = initial_ns_;
  return failed();
}

}  // namespace omni::referee_bridge

#pragma once
// Reconnect delays: exponential from `initial` up to `max` after every failed attempt or lost
// connection. A connection that stayed up at least `max` resets the delay to `initial`, so a box
// that accepts and closes at once (a third client rejected, a crash loop) is not hammered, and a
// box restarted after a long match is reached again quickly. Time in ns of the caller's clock.

#include <cstdint>

namespace omni::referee_bridge {

class Backoff {
 public:
  /// Throws std::invalid_argument unless 0 < initial_ns <= max_ns.
  Backoff(std::int64_t initial_ns, std::int64_t max_ns);

  /// An attempt failed: the delay before the next one (initial, 2 initial, ... max).
  std::int64_t failed();
  /// A connection was made at `now_ns`.
  void connected(std::int64_t now_ns);
  /// The connection made at connected() was lost at `now_ns`: the delay before the next attempt.
  std::int64_t lost(std::int64_t now_ns);

  std::int64_t initialNs() const noexcept { return initial_ns_; }
  std::int64_t maxNs() const noexcept { return max_ns_; }

 private:
  std::int64_t initial_ns_;
  std::int64_t max_ns_;
  std::int64_t next_ns_;
  std::int64_t connected_at_ns_ = 0;
};

}  // namespace omni::referee_bridge

#include "tmc200/kicker.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace omni::hw::tmc200 {
namespace {

struct Slot {
  int code;
  bool high;
};

// The 128 (duration code, level) pairs, weakest first by level × (code + 1); ties to 85 %.
// Integer weights 85 and 95 keep the ranking exact.
std::array<Slot, kKickStrengths> rankedSlots() {
  std::array<Slot, kKickStrengths> slots{};
  for (int c = 0; c < 64; ++c) {
    slots[2 * c] = {c, false};
    slots[2 * c + 1] = {c, true};
  }
  std::stable_sort(slots.begin(), slots.end(), [](const Slot& a, const Slot& b) {
    const int wa = (a.code + 1) * (a.high ? 95 : 85);
    const int wb = (b.code + 1) * (b.high ? 95 : 85);
    if (wa != wb) return wa < wb;
    return !a.high && b.high;
  });
  return slots;
}

}  // namespace

void KickerConfig::validate() const {
  using namespace std::chrono;
  if (duration_step < microseconds(10) || duration_step > milliseconds(10)) {
    throw std::invalid_argument("KickerConfig: duration_step must be in 10 us..10 ms");
  }
  if (min_spacing < nanoseconds(0) || min_spacing > seconds(10)) {
    throw std::invalid_argument("KickerConfig: min_spacing must be in 0..10 s");
  }
  for (int v : {port_value_low, port_value_high}) {
    if (v < 1 || v > 3) {
      throw std::invalid_argument("KickerConfig: port values must be 1..3, got " + std::to_string(v));
    }
  }
  if (port_value_low == port_value_high) {
    throw std::invalid_argument("KickerConfig: port_value_low and port_value_high must differ");
  }
}

KickPulse kickPulse(int strength, const KickerConfig& config) {
  if (strength < 1 || strength > kKickStrengths) {
    throw std::invalid_argument("kickPulse: strength must be 1..128, got " + std::to_string(strength));
  }
  static const std::array<Slot, kKickStrengths> kSlots = rankedSlots();
  const Slot s = kSlots[static_cast<std::size_t>(strength - 1)];
  KickPulse p;
  p.strength = strength;
  p.duration_code = s.code;
  p.high_level = s.high;
  p.duration = config.duration_step * (s.code + 1);
  p.port_value = s.high ? config.port_value_high : config.port_value_low;
  return p;
}

KickTimer::KickTimer(KickerConfig config) : config_(config) { config_.validate(); }

bool KickTimer::ready(std::chrono::nanoseconds now) const {
  if (active_) return false;
  return !last_start_ || now - *last_start_ >= config_.min_spacing;
}

std::optional<KickPulse> KickTimer::start(int strength, std::chrono::nanoseconds now) {
  if (!ready(now)) return std::nullopt;
  KickPulse p = kickPulse(strength, config_);
  last_start_ = now;
  active_ = p;
  return p;
}

std::optional<std::chrono::nanoseconds> KickTimer::pulseEnd() const {
  if (!active_ || !last_start_) return std::nullopt;
  return *last_start_ + active_->duration;
}

bool KickTimer::endDue(std::chrono::nanoseconds now) const {
  const auto end = pulseEnd();
  return end && now >= *end;
}

}  // namespace omni::hw::tmc200

#pragma once
// The kicker behind the board's port P1 (thesis ch. 2.1 "Kicker", TMC200.md "Kicking").
//
// The thesis robot selects a kick with 6 bits of pulse duration and 2 bits of voltage level
// (85 % / 95 %): 128 strengths. The TMC200 exposes two outputs (SP1L 0..3), and the public
// drivers time the pulse on the PC: `SP1L <fire>`, then `SP1L 0` once the pulse is over, with
// at least 400 ms between kicks. Here P1.6 (bit 0) switches the coil and P1.7 (bit 1) selects
// the 95 % level, so SP1L 1 fires at 85 % and SP1L 3 at 95 % (inferred from the public drivers'
// `SP1L 3`; both values are KickerConfig fields).
//
// Strength → pulse. Duration code c = 0..63 gives a pulse of (c + 1) × duration_step; the two
// levels give 128 pulses. Strength k (1..128) is the k-th weakest of them, ranked by the
// product level × duration (the coil current ramps with V·t, so the rod's impulse grows with
// it); ties go to the lower level. So strength rises monotonically, 1 = 85 % × 1 step and
// 128 = 95 % × 64 steps. The real pulse ends when the caller next services the driver after
// the pulse end (Driver::nextDeadline() says when).

#include <chrono>
#include <optional>

namespace omni::hw::tmc200 {

/// Number of kick strengths; strengths are 1..kKickStrengths, 0 means no kick.
inline constexpr int kKickStrengths = 128;

/// How strengths become SP1L pulses. Defaults: 0.5 ms steps (inferred: 0.5–32 ms pulses),
/// 400 ms spacing, SP1L 1 / SP1L 3 for the 85 % / 95 % levels (inferred).
struct KickerConfig {
  std::chrono::nanoseconds duration_step = std::chrono::microseconds(500);
  std::chrono::nanoseconds min_spacing = std::chrono::milliseconds(400);
  int port_value_low = 1;   ///< SP1L value that fires at 85 %
  int port_value_high = 3;  ///< SP1L value that fires at 95 %

  /// Throws std::invalid_argument unless 10 µs ≤ step ≤ 10 ms, 0 ≤ spacing ≤ 10 s and both port
  /// values are 1..3 and differ.
  void validate() const;
};

/// One kick pulse.
struct KickPulse {
  int strength = 0;                        ///< 1..128
  int duration_code = 0;                   ///< the 6-bit duration, 0..63
  bool high_level = false;                 ///< 95 % (true) or 85 % (false)
  std::chrono::nanoseconds duration{0};    ///< (duration_code + 1) × duration_step
  int port_value = 0;                      ///< the SP1L value that fires it
  double levelFraction() const { return high_level ? 0.95 : 0.85; }
};

/// The pulse of strength 1..128. Throws std::invalid_argument otherwise.
KickPulse kickPulse(int strength, const KickerConfig& config);

/// Kick timing on the PC side: at most one pulse at a time, starts ≥ min_spacing apart. Time
/// is the caller's (steady-clock) time.
class KickTimer {
 public:
  /// Validates the configuration (see KickerConfig::validate).
  explicit KickTimer(KickerConfig config = {});

  /// No pulse is running and the last start is at least min_spacing ago.
  bool ready(std::chrono::nanoseconds now) const;
  /// Starts a pulse if ready(now); otherwise returns nullopt and changes nothing.
  std::optional<KickPulse> start(int strength, std::chrono::nanoseconds now);
  bool pulseActive() const { return active_.has_value(); }
  /// The end time of the running pulse.
  std::optional<std::chrono::nanoseconds> pulseEnd() const;
  /// A pulse is running and its end time has come.
  bool endDue(std::chrono::nanoseconds now) const;
  /// Marks the running pulse as ended (SP1L 0 sent). The spacing still counts from its start.
  void end() { active_.reset(); }
  const KickerConfig& config() const { return config_; }

 private:
  KickerConfig config_;
  std::optional<std::chrono::nanoseconds> last_start_;
  std::optional<KickPulse> active_;
};

}  // namespace omni::hw::tmc200

#pragma once
// The match's statistics as the arbiter keeps them: score, shots, possession and the rule
// violations per kind and team, and their MatchReport form.
//
// Possession: the playing time (phase in play, between START and the next stoppage) is split
// by who controls the ball: a team whose robot holds it (both teams holding: half each);
// nobody holding: the team that last held or kicked it (or touched it last before a goal or
// out). Time before any robot ever controlled the ball goes to neither, so the two fractions
// add up to 1 once a team had the ball.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "msg/match.h"

namespace omni::arbiter {

enum class Violation { kSetPieceDistance, kBallHolding, kOutsideField, kCollision };
inline constexpr std::size_t kViolationKinds = 4;
/// "set_piece_distance", "ball_holding", "outside_field", "collision".
std::string_view violationName(Violation v);

class MatchStats {
 public:
  void goal(int team) { ++score_.at(static_cast<std::size_t>(team)); }
  void shot(int team) { ++shots_.at(static_cast<std::size_t>(team)); }
  void violation(Violation kind, int team) {
    ++violations_.at(static_cast<std::size_t>(kind)).at(static_cast<std::size_t>(team));
  }
  /// The team that controls the ball from now on (a hold, a kick, a touch).
  void control(int team) { controller_ = team; }
  /// dt_ns of playing time; `holding` says which teams hold the ball at its end.
  void play(std::int64_t dt_ns, std::array<bool, 2> holding);

  int score(int team) const { return score_.at(static_cast<std::size_t>(team)); }
  std::uint32_t shots(int team) const { return shots_.at(static_cast<std::size_t>(team)); }
  std::uint32_t violations(Violation kind, int team) const {
    return violations_.at(static_cast<std::size_t>(kind)).at(static_cast<std::size_t>(team));
  }
  std::int64_t playingTimeNs() const { return play_ns_; }
  /// Fraction of the playing time team controlled the ball (0 before any play).
  double possession(int team) const;

  /// Goals + shots + violations so far: grows exactly when one of them is counted.
  std::uint64_t countTotal() const;

  /// Score, shots, possession and all kinds x both teams of violations (zeros included).
  void fill(msg::MatchReport& report) const;

 private:
  std::array<std::uint8_t, 2> score_{};
  std::array<std::uint32_t, 2> shots_{};
  std::array<std::array<std::uint32_t, 2>, kViolationKinds> violations_{};
  std::array<std::int64_t, 2> possession_ns_{};
  std::int64_t play_ns_ = 0;
  std::optional<int> controller_;
};

}  // namespace omni::arbiter

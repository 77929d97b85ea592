#include "arbiter/match_stats.hpp"

#include <string>

namespace omni::arbiter {

std::string_view violationName(Violation v) {
  switch (v) {
    case Violation::kSetPieceDistance: return "set_piece_distance";
    case Violation::kBallHolding: return "ball_holding";
    case Violation::kOutsideField: return "outside_field";
    case Violation::kCollision: return "collision";
  }
  return "unknown";
}

void MatchStats::play(std::int64_t dt_ns, std::array<bool, 2> holding) {
  if (dt_ns <= 0) return;
  play_ns_ += dt_ns;
  if (holding[0] && holding[1]) {
    possession_ns_[0] += dt_ns / 2;
    possession_ns_[1] += dt_ns - dt_ns / 2;
  } else if (holding[0] || holding[1]) {
    possession_ns_[holding[0] ? 0 : 1] += dt_ns;
  } else if (controller_) {
    possession_ns_.at(static_cast<std::size_t>(*controller_)) += dt_ns;
  }
}

double MatchStats::possession(int team) const {
  if (play_ns_ <= 0) return 0.0;
  return static_cast<double>(possession_ns_.at(static_cast<std::size_t>(team))) / static_cast<double>(play_ns_);
}

std::uint64_t MatchStats::countTotal() const {
  std::uint64_t n = 0;
  for (std::size_t team = 0; team < 2; ++team) {
    n += score_[team] + shots_[team];
    for (const auto& kind : violations_) n += kind[team];
  }
  return n;
}

void MatchStats::fill(msg::MatchReport& report) const {
  report.score(score_);
  report.shots(shots_);
  report.possession({possession(0), possession(1)});
  report.violations().clear();
  for (std::size_t k = 0; k < kViolationKinds; ++k) {
    for (std::uint8_t team = 0; team < 2; ++team) {
      msg::ViolationCount v;
      v.kind(std::string(violationName(static_cast<Violation>(k))));
      v.team(team);
      v.count(violations_[k][team]);
      report.violations().push_back(v);
    }
  }
}

}  // namespace omni::arbiter

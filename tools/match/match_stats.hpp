#pragma once
// The result of a simulated match, aggregated from what the field domain carries: the arbiter's
// latest arbiter/report (score, shots, possession, violations, finished) and the arrival times
// of sim/truth (wall time per 20 ms lockstep tick, simulated seconds per wall second, the goals
// the simulator itself saw). Times are given by the caller (seconds since the launch).
//
// Team names in the result are "team0" and "team1": the team slots (team 0 attacks +x). In a
// local match both bridges are the RefBox's LOCALHOST team ("224.16.32.127" and
// "224.16.32.127:1"), so the slot is the only name that tells them apart.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "msg/match.h"
#include "msg/sim.h"

namespace omni::tools {

inline const std::array<std::string, 2> kTeamNames{"team0", "team1"};

/// "first_half", "post_game", ... for a RefereeStage.
std::string stageName(msg::RefereeStage stage);
/// "stop", "kickoff", ... for a RefereeCommand.
std::string commandName(msg::RefereeCommand command);

class MatchStats {
 public:
  /// One sim/truth sample that arrived at `wall_s`. Ticks may be skipped (a lost sample): the
  /// wall time between two samples is spread evenly over the ticks between them.
  void addTruth(const msg::SimTruth& truth, double wall_s);
  /// The arbiter's latest report (latest wins).
  void setReport(const msg::MatchReport& report);

  double simSeconds() const { return sim_s_; }
  std::uint64_t ticks() const { return last_tick_.value_or(0); }
  bool finished() const { return report_ && report_->finished(); }
  bool hasReport() const { return report_.has_value(); }
  /// Goals per slot, from the report (or, before the first report, from the simulator's events).
  std::array<int, 2> score() const;
  /// Simulated seconds per wall second from the first to the latest tick.
  double simSpeed() const;
  /// Wall seconds from the launch to the first tick (process start-up).
  std::optional<double> startupSeconds() const { return first_wall_; }

  /// One line for stderr: "sim 12.3 s  first_half  team0 1 : 0 team1  4.1x sim speed".
  std::string progressLine() const;
  /// The result object (see the README's "Matches" section for every key).
  nlohmann::ordered_json result() const;

 private:
  std::optional<msg::MatchReport> report_;
  std::optional<std::uint64_t> last_tick_;
  std::optional<double> first_wall_, last_wall_;
  double first_sim_s_ = 0.0, sim_s_ = 0.0;
  std::uint64_t lockstep_timeouts_ = 0;
  std::vector<double> tick_ms_;
  std::array<int, 2> sim_goals_{0, 0};
  std::array<int, 2> sim_kicks_{0, 0};
};

}  // namespace omni::tools

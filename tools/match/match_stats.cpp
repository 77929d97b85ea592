#include "match_stats.hpp"

#include <cstdio>

#include "eval/path_metrics.hpp"

namespace omni::tools {
namespace {

constexpr std::uint8_t kNoTeam = 255;

std::string slotName(std::uint8_t team) { return team < 2 ? kTeamNames[team] : "no_team"; }

}  // namespace

std::string stageName(msg::RefereeStage s) {
  switch (s) {
    case msg::STAGE_PRE_GAME: return "pre_game";
    case msg::STAGE_FIRST_HALF: return "first_half";
    case msg::STAGE_HALF_TIME: return "half_time";
    case msg::STAGE_SECOND_HALF: return "second_half";
    case msg::STAGE_OVERTIME_BREAK: return "overtime_break";
    case msg::STAGE_OVERTIME_FIRST_HALF: return "overtime_first_half";
    case msg::STAGE_OVERTIME_HALF_TIME: return "overtime_half_time";
    case msg::STAGE_OVERTIME_SECOND_HALF: return "overtime_second_half";
    case msg::STAGE_PENALTY_SHOOTOUT: return "penalty_shootout";
    case msg::STAGE_POST_GAME: return "post_game";
  }
  return "unknown";
}

std::string commandName(msg::RefereeCommand c) {
  static const char* const names[] = {
      "none", "stop", "start", "drop_ball", "kickoff", "freekick", "goalkick", "throwin",
      "corner", "penalty", "goal", "park", "reset", "end_part", "repair", "yellow_card",
      "red_card", "substitution", "subgoal", "repair_end", "double_yellow", "is_alive",
      "first_half", "second_half", "first_half_overtime", "second_half_overtime", "half_time",
      "end_game", "game_over", "welcome"};
  const auto i = static_cast<std::size_t>(c);
  return i < sizeof(names) / sizeof(names[0]) ? names[i] : "unknown";
}

void MatchStats::addTruth(const msg::SimTruth& t, double wall_s) {
  for (const msg::SimEvent& e : t.events()) {
    // Team 0 attacks the goal at +x, team 1 the goal at −x (own goals count for the attacker).
    if (e.kind() == msg::SIM_EVENT_GOAL && e.goal_side() != 0) ++sim_goals_[e.goal_side() > 0 ? 0 : 1];
    if (e.kind() == msg::SIM_EVENT_KICK && e.team() < 2) ++sim_kicks_[e.team()];
  }
  lockstep_timeouts_ = t.lockstep_timeouts();
  if (t.tick() == 0) return;  // tick 0 is published before the boards are up
  if (last_tick_ && t.tick() <= *last_tick_) return;
  const double sim = static_cast<double>(t.sim_time_ns()) * 1e-9;
  if (!last_tick_) {
    first_wall_ = wall_s;
    first_sim_s_ = sim;
  } else {
    const auto gap = t.tick() - *last_tick_;
    const double per_tick_ms = (wall_s - *last_wall_) * 1e3 / static_cast<double>(gap);
    for (std::uint64_t i = 0; i < gap; ++i) tick_ms_.push_back(per_tick_ms);
  }
  last_tick_ = t.tick();
  last_wall_ = wall_s;
  sim_s_ = sim;
}

void MatchStats::setReport(const msg::MatchReport& r) { report_ = r; }

std::array<int, 2> MatchStats::score() const {
  if (!report_) return sim_goals_;
  return {report_->score()[0], report_->score()[1]};
}

double MatchStats::simSpeed() const {
  if (!first_wall_ || !last_wall_ || *last_wall_ <= *first_wall_) return 0.0;
  return (sim_s_ - first_sim_s_) / (*last_wall_ - *first_wall_);
}

std::string MatchStats::progressLine() const {
  const auto s = score();
  char line[200];
  std::snprintf(line, sizeof line, "sim %.1f s  %s  %s %d : %d %s  %.1fx sim speed", sim_s_,
                report_ ? stageName(report_->stage()).c_str() : "no_report", kTeamNames[0].c_str(),
                s[0], s[1], kTeamNames[1].c_str(), simSpeed());
  return line;
}

nlohmann::ordered_json MatchStats::result() const {
  nlohmann::ordered_json out;
  const auto s = score();
  out["score"] = {{kTeamNames[0], s[0]}, {kTeamNames[1], s[1]}};
  nlohmann::ordered_json shots, possession;
  nlohmann::ordered_json violations = nlohmann::ordered_json::object();
  std::uint64_t violations_total = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    shots[kTeamNames[i]] = report_ ? report_->shots()[i] : static_cast<std::uint32_t>(sim_kicks_[i]);
    possession[kTeamNames[i]] = report_ ? report_->possession()[i] : 0.0;
  }
  if (report_) {
    for (const msg::ViolationCount& v : report_->violations()) {
      auto& team = violations[slotName(v.team() < 2 ? v.team() : kNoTeam)];
      if (!team.is_object()) team = nlohmann::ordered_json::object();
      const std::uint64_t before = team.contains(v.kind()) ? team[v.kind()].get<std::uint64_t>() : 0;
      team[v.kind()] = before + v.count();
      violations_total += v.count();
    }
  }
  out["shots"] = shots;
  out["possession"] = possession;
  out["violations"] = violations;
  out["violations_total"] = violations_total;
  out["sim_goals"] = {{kTeamNames[0], sim_goals_[0]}, {kTeamNames[1], sim_goals_[1]}};
  out["finished"] = finished();
  out["stage"] = report_ ? stageName(report_->stage()) : "no_report";
  out["last_command"] = report_ ? commandName(report_->last_command()) : "none";
  out["sim_seconds"] = sim_s_;
  out["ticks"] = ticks();
  const eval::Percentiles c = eval::percentiles(tick_ms_);
  out["cycle_ms_mean"] = c.mean;
  out["cycle_ms_median"] = c.median;
  out["cycle_ms_p99"] = c.p99;
  out["cycle_ms_max"] = c.max;
  out["sim_speed"] = simSpeed();
  out["lockstep_timeouts"] = lockstep_timeouts_;
  if (first_wall_) out["startup_s"] = *first_wall_;
  return out;
}

}  // namespace omni::tools

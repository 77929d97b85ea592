#include <gtest/gtest.h>

#include "match_stats.hpp"

namespace omni::tools {
namespace {

constexpr std::int64_t kTickNs = 20'000'000;

msg::SimTruth truth(std::uint64_t tick, std::vector<msg::SimEvent> events = {}, std::uint64_t timeouts = 0) {
  msg::SimTruth t;
  t.tick(tick);
  t.sim_time_ns(static_cast<std::int64_t>(tick) * kTickNs);
  t.events(events);
  t.lockstep_timeouts(timeouts);
  return t;
}

msg::SimEvent event(msg::SimEventKind kind, std::uint8_t team, std::int8_t side = 0) {
  msg::SimEvent e;
  e.kind(kind);
  e.team(team);
  e.goal_side(side);
  return e;
}

msg::MatchReport report(std::uint8_t s0, std::uint8_t s1, bool finished) {
  msg::MatchReport r;
  r.sim_time_ns(60'000'000'000);
  r.stage(finished ? msg::STAGE_POST_GAME : msg::STAGE_SECOND_HALF);
  r.last_command(msg::COMMAND_START);
  r.score({s0, s1});
  r.shots({5, 2});
  r.possession({0.6, 0.3});
  msg::ViolationCount v;
  v.kind("collision");
  v.team(0);
  v.count(3);
  msg::ViolationCount w = v;
  w.kind("ball_holding");
  w.team(1);
  w.count(1);
  msg::ViolationCount n = v;
  n.team(255);
  n.count(2);
  r.violations({v, w, n, v});
  r.finished(finished);
  return r;
}

TEST(MatchStats, WallTimePerTickAndSimSpeedFromTruthArrivals) {
  MatchStats s;
  s.addTruth(truth(0), 0.5);    // before the boards: not a tick
  s.addTruth(truth(1), 10.0);   // start-up took 10 s
  s.addTruth(truth(2), 10.01);
  s.addTruth(truth(3), 10.02);
  s.addTruth(truth(5), 10.06);  // tick 4 lost: 40 ms spread over two ticks
  s.addTruth(truth(5), 10.07);  // a repeat is ignored
  const auto r = s.result();
  EXPECT_NEAR(r["cycle_ms_mean"].get<double>(), 15.0, 1e-9);  // (10 + 10 + 20 + 20) / 4
  EXPECT_NEAR(r["cycle_ms_max"].get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(r["cycle_ms_p99"].get<double>(), 20.0, 1e-9);
  // 4 ticks (80 ms simulated) in 60 ms of wall time.
  EXPECT_NEAR(s.simSpeed(), 0.08 / 0.06, 1e-9);
  EXPECT_NEAR(r["sim_speed"].get<double>(), 0.08 / 0.06, 1e-9);
  EXPECT_NEAR(r["startup_s"].get<double>(), 10.0, 1e-12);
  EXPECT_NEAR(r["sim_seconds"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(r["ticks"].get<std::uint64_t>(), 5u);
}

TEST(MatchStats, ScoreShotsPossessionAndViolationsFromTheReport) {
  MatchStats s;
  s.addTruth(truth(1), 1.0);
  EXPECT_FALSE(s.finished());
  s.setReport(report(1, 0, false));
  EXPECT_FALSE(s.finished());
  s.setReport(report(2, 1, true));  // the latest wins
  EXPECT_TRUE(s.finished());
  const auto r = s.result();
  EXPECT_EQ(r["score"]["team0"], 2);
  EXPECT_EQ(r["score"]["team1"], 1);
  EXPECT_EQ(r["shots"]["team0"], 5u);
  EXPECT_EQ(r["shots"]["team1"], 2u);
  EXPECT_DOUBLE_EQ(r["possession"]["team0"].get<double>(), 0.6);
  EXPECT_DOUBLE_EQ(r["possession"]["team1"].get<double>(), 0.3);
  // Counts of the same kind and team add up; a team-less violation goes under "no_team".
  EXPECT_EQ(r["violations"]["team0"]["collision"], 6u);
  EXPECT_EQ(r["violations"]["team1"]["ball_holding"], 1u);
  EXPECT_EQ(r["violations"]["no_team"]["collision"], 2u);
  EXPECT_EQ(r["violations_total"], 9u);
  EXPECT_EQ(r["finished"], true);
  EXPECT_EQ(r["stage"], "post_game");
  EXPECT_EQ(r["last_command"], "start");
}

TEST(MatchStats, TheSimulatorsOwnGoalsAndKicksCountBeforeAnyReport) {
  MatchStats s;
  // Team 0 attacks the goal at +x, team 1 the goal at −x.
  s.addTruth(truth(1, {event(msg::SIM_EVENT_KICK, 0), event(msg::SIM_EVENT_GOAL, 0, +1)}), 1.0);
  s.addTruth(truth(2, {event(msg::SIM_EVENT_GOAL, 0, -1), event(msg::SIM_EVENT_KICK, 1),
                       event(msg::SIM_EVENT_COLLISION, 1), event(msg::SIM_EVENT_KICK, 255)}, 7), 1.1);
  EXPECT_FALSE(s.hasReport());
  EXPECT_EQ(s.score(), (std::array<int, 2>{1, 1}));
  const auto r = s.result();
  EXPECT_EQ(r["sim_goals"]["team0"], 1);
  EXPECT_EQ(r["sim_goals"]["team1"], 1);
  EXPECT_EQ(r["score"]["team0"], 1);
  EXPECT_EQ(r["shots"]["team0"], 1u);
  EXPECT_EQ(r["shots"]["team1"], 1u);
  EXPECT_EQ(r["lockstep_timeouts"], 7u);
  EXPECT_EQ(r["stage"], "no_report");
  EXPECT_TRUE(r["violations"].is_object());
  EXPECT_TRUE(r["violations"].empty());
  // The report's score wins once there is one.
  s.setReport(report(0, 0, false));
  EXPECT_EQ(s.score(), (std::array<int, 2>{0, 0}));
}

TEST(MatchStats, EmptyMatchGivesZerosAndAProgressLine) {
  MatchStats s;
  const auto r = s.result();
  EXPECT_EQ(r["cycle_ms_mean"].get<double>(), 0.0);
  EXPECT_EQ(r["sim_speed"].get<double>(), 0.0);
  EXPECT_FALSE(r.contains("startup_s"));
  EXPECT_EQ(s.progressLine().find("sim 0.0 s"), 0u);
  s.setReport(report(3, 1, false));
  EXPECT_NE(s.progressLine().find("team0 3 : 1 team1"), std::string::npos) << s.progressLine();
  EXPECT_NE(s.progressLine().find("second_half"), std::string::npos);
}

TEST(MatchStats, NamesOfStagesAndCommands) {
  EXPECT_EQ(stageName(msg::STAGE_FIRST_HALF), "first_half");
  EXPECT_EQ(commandName(msg::COMMAND_KICKOFF), "kickoff");
  EXPECT_EQ(commandName(msg::COMMAND_WELCOME), "welcome");
  EXPECT_EQ(commandName(msg::COMMAND_GAME_OVER), "game_over");
}

}  // namespace
}  // namespace omni::tools

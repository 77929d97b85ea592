// The arbiter's counting: every violation kind exactly once per occurrence, shots, possession,
// the report's timing and content, the config keys, and bad samples dropped without a trace.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "arbiter/arbiter_config.hpp"
#include "arbiter/truth_checks.hpp"
#include "arbiter_test_support.hpp"
#include "frame/config.hpp"

namespace omni::arbiter {
namespace {

using test::Field;
constexpr std::int64_t kS = 1'000'000'000;
const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::uint32_t total(const Field& f, const std::string& kind) { return f.violations(kind, 0) + f.violations(kind, 1); }

// --- ball holding (thesis ch. 7.1: 4 s, 1 m) ---

TEST(ArbiterHolding, HoldingLongerThanFourSecondsCountsOnce) {
  ArbiterConfig c;
  c.stuck_s = 600.0;  // the ball lies still at the centre all the time
  Field f(c);
  test::startPlaying(f);
  f.bots[0].holds = true;
  f.run(4.02);  // held for exactly 4 s between the first and the last sample
  EXPECT_EQ(total(f, "ball_holding"), 0u);
  f.tick();  // 4.02 s
  EXPECT_EQ(f.violations("ball_holding", 0), 1u);
  f.run(6.0);
  EXPECT_EQ(f.violations("ball_holding", 0), 1u);  // the same holding
  f.bots[0].holds = false;
  f.tick();
  f.bots[0].holds = true;
  f.run(4.1);
  EXPECT_EQ(f.violations("ball_holding", 0), 2u);  // a new holding
  EXPECT_EQ(f.violations("ball_holding", 1), 0u);
}

TEST(ArbiterHolding, DrivingMoreThanOneMetreWithTheBallCountsOnce) {
  Field f;
  test::startPlaying(f);
  f.bots[2].holds = true;
  for (int i = 0; i < 50; ++i) {  // 1.5 m/s for 1 s
    f.bots[2].x -= 0.03;
    f.bots[2].vx = 1.5;
    f.tick();
    EXPECT_EQ(f.violations("ball_holding", 1), i < 34 ? 0u : 1u) << i;  // beyond 1 m after 34 steps
  }
  EXPECT_EQ(f.violations("ball_holding", 0), 0u);
}

TEST(ArbiterHolding, ShortHoldingsAndHoldingOutsidePlayDoNotCount) {
  Field f;
  f.bots[0].holds = true;
  test::startPlaying(f);  // held during the kick-off set piece: not counted, the clock starts at START
  f.run(3.0);
  f.bots[0].holds = false;
  f.run(1.0);
  f.bots[0].holds = true;
  f.run(3.9);
  EXPECT_EQ(total(f, "ball_holding"), 0u);
}

// --- outside the field ---

TEST(ArbiterOutside, EachExcursionBeyondTheMarginCountsOnce) {
  Field f;
  test::startPlaying(f);
  f.bots[1].y = 6.45;  // 0.45 m beyond: inside the margin
  f.run(1.0);
  EXPECT_EQ(total(f, "outside_field"), 0u);
  f.bots[1].y = 6.55;
  f.run(2.0);
  EXPECT_EQ(f.violations("outside_field", 0), 1u);
  f.bots[1].y = 6.3;
  f.tick();
  f.bots[1].y = -6.6;
  f.tick();
  f.bots[3].x = -9.6;  // beyond the goal line
  f.run(1.0);
  EXPECT_EQ(f.violations("outside_field", 0), 2u);
  EXPECT_EQ(f.violations("outside_field", 1), 1u);
}

TEST(ArbiterOutside, BeforeTheGameNothingCounts) {
  Field f;
  f.bots[1].y = 7.0;
  f.run(1.0);
  EXPECT_EQ(total(f, "outside_field"), 0u);
}

// --- collisions ---

TEST(ArbiterCollision, RobotsOfDifferentTeamsCountOnceForEachTeam) {
  Field f;
  test::startPlaying(f);
  f.bots[1] = {0, 2, 0.0, 3.0};
  f.bots[3] = {1, 2, 0.49, 3.05};
  f.tick({test::event(msg::SIM_EVENT_COLLISION, 0.245, 3.025, 0, 2)});  // contact at the midpoint
  EXPECT_EQ(f.violations("collision", 0), 1u);
  EXPECT_EQ(f.violations("collision", 1), 1u);
  f.tick();  // the contact lasts: field_sim reports the onset only
  EXPECT_EQ(total(f, "collision"), 2u);
}

TEST(ArbiterCollision, TeamMatesWallsAndObstaclesDoNotCount) {
  Field f;
  test::startPlaying(f);
  f.bots[0] = {0, 1, 0.0, 3.0};
  f.bots[1] = {0, 2, 0.5, 3.0};
  f.tick({test::event(msg::SIM_EVENT_COLLISION, 0.25, 3.0, 0, 1)});  // team mates
  f.bots[2] = {1, 1, 2.0, 6.75};
  f.tick({test::event(msg::SIM_EVENT_COLLISION, 2.0, 7.0, 1, 1)});  // the border wall
  f.bots[3] = {1, 2, -3.0, -3.0};
  f.tick({test::event(msg::SIM_EVENT_COLLISION, -3.25, -3.0, 1, 2)});  // an obstacle at (-3.5, -3)
  EXPECT_EQ(total(f, "collision"), 0u);
}

// --- set piece distance ---

TEST(ArbiterSetPiece, OpponentTooCloseCountsOncePerRobotAndDelaysStart) {
  Field f;
  f.bots[2] = {1, 1, 2.0, 0.0};   // 2 m from the kick-off spot
  f.bots[3] = {1, 2, -1.0, 1.0};  // 1.4 m
  f.bots[1] = {0, 2, 0.3, 0.0};   // the kicking team may stand at the ball
  f.run(4.98);                    // call at 2 s, grace 3 s
  EXPECT_EQ(total(f, "set_piece_distance"), 0u);
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  EXPECT_EQ(f.calls.back().sim_time_ns(), 7 * kS);  // not positioned: START at the timeout
  EXPECT_EQ(f.violations("set_piece_distance", 1), 2u);
  EXPECT_EQ(f.violations("set_piece_distance", 0), 0u);
}

TEST(ArbiterSetPiece, EachSetPieceCountsAnew) {
  Field f;
  test::startPlaying(f);
  f.bots[0] = {0, 1, 1.0, 5.0};  // near the coming throw-in spot of team 1
  f.tick({test::event(msg::SIM_EVENT_BALL_OUT, 0.0, 6.3, 0)});
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  EXPECT_EQ(f.violations("set_piece_distance", 0), 1u);
  f.tick({test::event(msg::SIM_EVENT_BALL_OUT, 0.5, 6.3, 0)});
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  EXPECT_EQ(f.violations("set_piece_distance", 0), 2u);
}

TEST(ArbiterSetPiece, OpponentsLeavingInTimeAreNotCounted) {
  Field f;
  f.bots[2] = {1, 1, 2.0, 0.0};
  f.run(4.0);
  f.bots[2].x = 3.5;  // moved away within the grace time
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  EXPECT_EQ(total(f, "set_piece_distance"), 0u);
  EXPECT_EQ(f.calls.back().sim_time_ns(), 4 * kS);  // clear now, and nobody moved for 1 s
}

// --- shots and possession ---

TEST(ArbiterStats, ShotsAreKickEventsPerTeam) {
  Field f;
  f.tick({test::event(msg::SIM_EVENT_KICK, 0.0, 0.0, 0)});  // before the game: no shot
  test::startPlaying(f);
  f.tick({test::event(msg::SIM_EVENT_KICK, 1.0, 0.0, 0, 1), test::event(msg::SIM_EVENT_KICK, 2.0, 0.0, 1, 2)});
  f.tick({test::event(msg::SIM_EVENT_KICK, 1.0, 0.0, 0, 2)});
  const msg::MatchReport r = f.arbiter.report();
  EXPECT_EQ(r.shots()[0], 2u);
  EXPECT_EQ(r.shots()[1], 1u);
}

TEST(ArbiterStats, PossessionSplitsPlayingTimeByControl) {
  Field f;
  test::startPlaying(f);  // the START sample is the last one of the set piece
  f.run(1.0);             // nobody controlled the ball yet: neither team
  f.bots[0].holds = true;
  f.run(1.0);  // team 0 holds (the first interval ends at the first holding sample)
  f.bots[0].holds = false;
  f.bots[2].holds = true;
  f.run(2.0);  // team 1 holds
  f.bots[2].holds = false;
  f.run(1.0);  // loose: team 1 had it last
  f.bots[0].holds = true;
  f.bots[2].holds = true;
  f.run(1.0);  // both: half each
  f.tick();
  const MatchStats& s = f.arbiter.stats();
  EXPECT_EQ(s.playingTimeNs(), 6 * kS + test::kTickNs);
  const double play = static_cast<double>(s.playingTimeNs());
  EXPECT_NEAR(s.possession(0) * play, 1.5e9 + 0.5 * test::kTickNs, 1.0);
  EXPECT_NEAR(s.possession(1) * play, 3.5e9 + 0.5 * test::kTickNs, 1.0);
  EXPECT_NEAR(s.possession(0) + s.possession(1), (play - 1.0e9) / play, 1e-12);
  const msg::MatchReport r = f.arbiter.report();
  EXPECT_DOUBLE_EQ(r.possession()[0], s.possession(0));
  EXPECT_DOUBLE_EQ(r.possession()[1], s.possession(1));
}

TEST(ArbiterStats, KickGivesControlAndStoppagesAreNoPlayingTime) {
  Field f;
  test::startPlaying(f);
  f.tick({test::event(msg::SIM_EVENT_KICK, 0.0, 0.0, 1)});
  f.run(1.0);
  f.tick({test::event(msg::SIM_EVENT_BALL_OUT, 0.0, -6.3, 1)});  // stopped from here
  f.run(1.0);
  const MatchStats& s = f.arbiter.stats();
  EXPECT_EQ(s.playingTimeNs(), 1 * kS + 2 * test::kTickNs);
  EXPECT_NEAR(s.possession(1), 1.0 - static_cast<double>(test::kTickNs) / static_cast<double>(s.playingTimeNs()), 1e-12);
  EXPECT_EQ(s.possession(0), 0.0);
}

// --- the report ---

TEST(ArbiterReport, AfterEveryChangeAndOncePerSimulatedSecond) {
  Field f;
  Arbiter::Output first = f.tick();
  ASSERT_TRUE(first.report);  // the first sample
  int reports = 0;
  for (int i = 0; i < 50; ++i) reports += f.tick().report ? 1 : 0;  // 0.02 .. 1.00 s
  EXPECT_EQ(reports, 1);
  EXPECT_EQ(f.reports.back().sim_time_ns(), kS);
  f.run(0.98);
  Arbiter::Output call = f.tick();  // 2.00 s: the kick-off
  ASSERT_EQ(call.calls.size(), 2u);
  ASSERT_TRUE(call.report);
  EXPECT_EQ(call.report->last_command(), msg::COMMAND_FIRST_HALF);
  EXPECT_EQ(call.report->stage(), msg::STAGE_FIRST_HALF);
  ASSERT_EQ(call.report->violations().size(), 8u);  // 4 kinds x 2 teams, zeros included
  test::startPlaying(f);
  Arbiter::Output shot = f.tick({test::event(msg::SIM_EVENT_KICK, 0.0, 0.0, 0)});
  ASSERT_TRUE(shot.report);
  EXPECT_EQ(shot.report->shots()[0], 1u);
}

// --- bad input ---

TEST(ArbiterInput, BadSamplesAreDroppedAndChangeNothing) {
  Field f;
  test::startPlaying(f);
  const std::size_t calls = f.calls.size();
  const std::uint64_t accepted = f.arbiter.accepted();
  const msg::SimEvent goal = test::event(msg::SIM_EVENT_GOAL, 9.3, 0.0, 0, 1, +1);
  std::vector<msg::SimTruth> bad;
  auto with = [&](auto edit) {
    msg::SimTruth m = f.truth({goal});
    edit(m);
    bad.push_back(m);
  };
  with([](msg::SimTruth& m) { m.robots()[0].pose().x(kNan); });
  with([](msg::SimTruth& m) { m.robots()[1].pose().theta(kInf); });
  with([](msg::SimTruth& m) { m.robots()[2].velocity().vy(kNan); });
  with([](msg::SimTruth& m) { m.robots()[0].team(2); });
  with([](msg::SimTruth& m) { m.robots()[0].robot(0); });
  with([](msg::SimTruth& m) {  // robot 0/1 twice
    m.robots()[1].team(0);
    m.robots()[1].robot(1);
  });
  with([](msg::SimTruth& m) { m.ball_position().y(kNan); });
  with([](msg::SimTruth& m) { m.ball_velocity().x(kInf); });
  with([](msg::SimTruth& m) { m.ball_position().x(1e6); });
  with([](msg::SimTruth& m) { m.events()[0].position().x(kNan); });
  with([](msg::SimTruth& m) { m.events()[0].goal_side(0); });
  with([](msg::SimTruth& m) { m.events()[0].team(7); });
  with([](msg::SimTruth& m) { m.events()[0].kind(static_cast<msg::SimEventKind>(9)); });
  with([](msg::SimTruth& m) { m.sim_time_ns(m.sim_time_ns() - test::kTickNs); });  // the last tick again
  with([](msg::SimTruth& m) { m.sim_time_ns(m.sim_time_ns() - 10 * test::kTickNs); });  // backwards
  with([](msg::SimTruth& m) { m.events().push_back(test::event(msg::SIM_EVENT_KICK, 0.0, 0.0, 255)); });
  const msg::MatchReport before = f.arbiter.report();
  for (const msg::SimTruth& m : bad) {
    const Arbiter::Output out = f.feed(m);
    EXPECT_TRUE(out.rejected);
    EXPECT_TRUE(out.calls.empty());
    EXPECT_TRUE(out.placements.empty());
    EXPECT_FALSE(out.report);
  }
  EXPECT_EQ(f.arbiter.rejected(), bad.size());
  EXPECT_EQ(f.arbiter.accepted(), accepted);
  EXPECT_EQ(f.calls.size(), calls);
  const msg::MatchReport after = f.arbiter.report();
  EXPECT_EQ(after.score(), before.score());
  EXPECT_EQ(after.sim_time_ns(), before.sim_time_ns());
  EXPECT_EQ(f.arbiter.phase(), Phase::kInPlay);
  // The next good sample is taken as if the bad ones never came.
  EXPECT_FALSE(f.tick().rejected);
  EXPECT_EQ(f.arbiter.stats().playingTimeNs(), test::kTickNs);
}

TEST(ArbiterInput, TruthFromFieldSimShapeIsAccepted) {
  Field f;
  msg::SimTruth m = f.truth({test::event(msg::SIM_EVENT_BALL_OUT, 0.0, 6.3, 255),
                             test::event(msg::SIM_EVENT_COLLISION, 0.0, 6.3, 1, 1)});
  EXPECT_FALSE(truthProblem(m));
}

// --- config ---

TEST(ArbiterConfigKeys, DefaultsAndOverrides) {
  frame::ConfigSchema schema;
  declareArbiterKeys(schema);
  const ArbiterConfig d = readArbiterConfig(schema.defaults());
  EXPECT_EQ(d.start_delay_s, 2.0);
  EXPECT_EQ(d.setpiece_timeout_s, 5.0);
  EXPECT_EQ(d.setpiece_grace_s, 3.0);
  EXPECT_EQ(d.stuck_s, 8.0);
  EXPECT_EQ(d.half_minutes, 1.0);
  EXPECT_EQ(d.halves, 2);
  EXPECT_EQ(d.holding_s, 4.0);
  EXPECT_EQ(d.holding_distance_m, 1.0);
  EXPECT_EQ(d.field.length, 18.0);
  const ArbiterConfig c = readArbiterConfig(schema.defaults(
      {{"arbiter.half_minutes", "1.5"}, {"arbiter.halves", "1"}, {"arbiter.field", "lab"}}));
  EXPECT_EQ(c.half_minutes, 1.5);
  EXPECT_EQ(c.halves, 1);
  EXPECT_NEAR(c.field.length, 5.1, 1e-12);
  EXPECT_THROW(schema.defaults({{"arbiter.halves", "3"}}), frame::ConfigError);
}

}  // namespace
}  // namespace omni::arbiter

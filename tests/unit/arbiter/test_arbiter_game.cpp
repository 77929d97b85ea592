// The arbiter's game flow from synthetic ground truth: the first kick-off, goals, balls out
// over each line, stuck balls and scrums, halves and the end, each as its exact call sequence
// with teams, times and ball placements.

#include <gtest/gtest.h>

#include <vector>

#include "arbiter_test_support.hpp"

namespace omni::arbiter {
namespace {

using test::Field;
using Cmds = std::vector<msg::RefereeCommand>;

constexpr std::int64_t kS = 1'000'000'000;

TEST(ArbiterStart, KickOffForTeamZeroAfterTheStartDelayThenStartWhenPositioned) {
  Field f;
  f.run(1.98);
  EXPECT_TRUE(f.calls.empty());
  EXPECT_EQ(f.arbiter.phase(), Phase::kPreGame);
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  ASSERT_EQ(f.commands(), (Cmds{msg::COMMAND_KICKOFF, msg::COMMAND_FIRST_HALF, msg::COMMAND_START}));
  EXPECT_EQ(f.calls[0].target_team(), 0);
  EXPECT_EQ(f.calls[1].target_team(), kNoTeam);
  EXPECT_EQ(f.calls[2].target_team(), kNoTeam);
  EXPECT_EQ(f.calls[0].sim_time_ns(), 2 * kS);
  EXPECT_EQ(f.calls[2].sim_time_ns(), 3 * kS);  // everybody still for 1 s after the call
  for (std::size_t i = 0; i < f.calls.size(); ++i) EXPECT_EQ(f.calls[i].seq(), i + 1);
  ASSERT_EQ(f.placements.size(), 1u);
  EXPECT_EQ(f.placements[0].kind(), msg::SIM_CONTROL_PLACE_BALL);
  EXPECT_EQ(f.placements[0].position().x(), 0.0);
  EXPECT_EQ(f.placements[0].position().y(), 0.0);
  EXPECT_EQ(f.arbiter.phase(), Phase::kInPlay);
  EXPECT_EQ(f.arbiter.report().stage(), msg::STAGE_FIRST_HALF);
}

TEST(ArbiterStart, MovingRobotsGetTheSetPieceTimeout) {
  Field f;
  f.bots[0].vx = 0.5;
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  EXPECT_EQ(f.calls.back().sim_time_ns(), 7 * kS);  // call at 2 s + 5 s
}

TEST(ArbiterStart, StartWaitsOneStillSecondAfterTheLastMove) {
  Field f;
  f.bots[1].vx = 0.3;
  f.run(3.5);  // the kick-off was called at 2 s, robot 0/2 still moving at 3.5 s
  EXPECT_EQ(f.commands().size(), 2u);
  f.bots[1].vx = 0.05;  // slower than still_speed: stands still
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  EXPECT_EQ(f.calls.back().sim_time_ns(), 3 * kS + 480'000'000 + kS);
}

TEST(ArbiterStart, FirstKickOffTeamIsConfigurable) {
  ArbiterConfig c;
  c.first_kickoff = 1;
  c.start_delay_s = 0.5;
  Field f(c);
  ASSERT_TRUE(f.runUntil(msg::COMMAND_KICKOFF));
  EXPECT_EQ(f.calls[0].target_team(), 1);
  EXPECT_EQ(f.calls[0].sim_time_ns(), kS / 2);
}

TEST(ArbiterGoal, GoalAtPlusXIsTeamZerosThenKickOffForTeamOne) {
  Field f;
  test::startPlaying(f);
  const std::size_t from = f.calls.size();
  f.ball_x = 9.3;
  f.tick({test::event(msg::SIM_EVENT_GOAL, 9.3, 0.2, 1, 2, +1)});  // an own goal of team 1
  const std::int64_t goal_t = f.t_ns - test::kTickNs;
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, msg::COMMAND_GOAL}));
  EXPECT_EQ(f.calls[from + 1].target_team(), 0);
  EXPECT_EQ(f.arbiter.report().score()[0], 1);
  EXPECT_EQ(f.arbiter.report().score()[1], 0);
  const std::size_t placed = f.placements.size();
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, msg::COMMAND_GOAL, msg::COMMAND_KICKOFF, msg::COMMAND_START}));
  EXPECT_EQ(f.calls[from + 2].target_team(), 1);
  EXPECT_EQ(f.calls[from + 2].sim_time_ns(), goal_t + kS);  // restart_delay_s after the STOP
  EXPECT_EQ(f.calls[from + 3].sim_time_ns(), goal_t + 2 * kS);
  ASSERT_EQ(f.placements.size(), placed + 1);
  EXPECT_EQ(f.placements.back().position().x(), 0.0);
  EXPECT_EQ(f.placements.back().position().y(), 0.0);
  EXPECT_EQ(f.placements.back().seq(), placed + 1);
}

TEST(ArbiterGoal, GoalAtMinusXIsTeamOnesThenKickOffForTeamZero) {
  Field f;
  test::startPlaying(f);
  const std::size_t from = f.calls.size();
  f.tick({test::event(msg::SIM_EVENT_GOAL, -9.3, 0.0, 1, 1, -1)});
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, msg::COMMAND_GOAL, msg::COMMAND_KICKOFF, msg::COMMAND_START}));
  EXPECT_EQ(f.calls[from + 1].target_team(), 1);
  EXPECT_EQ(f.calls[from + 2].target_team(), 0);
  EXPECT_EQ(f.arbiter.report().score()[1], 1);
}

TEST(ArbiterGoal, EventsOutsidePlayAreIgnored) {
  Field f;
  f.run(2.5);  // kick-off called, not started
  const std::size_t from = f.calls.size();
  f.tick({test::event(msg::SIM_EVENT_GOAL, 9.3, 0.0, 0, 1, +1), test::event(msg::SIM_EVENT_BALL_OUT, 0.0, 6.3, 0)});
  EXPECT_EQ(f.calls.size(), from);
  EXPECT_EQ(f.arbiter.report().score()[0], 0);
}

struct OutCase {
  double x, y;          // where the ball went out
  std::uint8_t last;    // last touch
  msg::RefereeCommand command;
  std::uint8_t team;
  double px, py;        // placement
};

class ArbiterOut : public ::testing::TestWithParam<OutCase> {};

TEST_P(ArbiterOut, StopSetPieceForTheRightTeamAtTheRightSpotThenStart) {
  const OutCase c = GetParam();
  Field f;
  test::startPlaying(f);
  const std::size_t from = f.calls.size();
  f.ball_x = c.x;
  f.ball_y = c.y;
  f.tick({test::event(msg::SIM_EVENT_BALL_OUT, c.x, c.y, c.last)});
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP}));
  const std::size_t placed = f.placements.size();
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, c.command, msg::COMMAND_START}));
  EXPECT_EQ(f.calls[from + 1].target_team(), c.team);
  ASSERT_EQ(f.placements.size(), placed + 1);
  EXPECT_NEAR(f.placements.back().position().x(), c.px, 1e-12);
  EXPECT_NEAR(f.placements.back().position().y(), c.py, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    EachLine, ArbiterOut,
    ::testing::Values(
        // touch lines: throw-in for the other team, 0.25 m inside at the out point
        OutCase{2.0, 6.2, 0, msg::COMMAND_THROWIN, 1, 2.0, 5.75},
        OutCase{-3.5, -6.15, 1, msg::COMMAND_THROWIN, 0, -3.5, -5.75},
        OutCase{8.95, -6.2, 1, msg::COMMAND_THROWIN, 0, 8.75, -5.75},  // x clamped inside
        // nobody touched it: drop ball 0.5 m inside
        OutCase{1.0, 6.2, kNoTeam, msg::COMMAND_DROP_BALL, kNoTeam, 1.0, 5.5},
        // goal line at +x (team 1 defends): attackers last -> goal kick, defenders last -> corner
        OutCase{9.2, 1.0, 0, msg::COMMAND_GOALKICK, 1, 8.25, 1.75},
        OutCase{9.2, -1.5, 1, msg::COMMAND_CORNER, 0, 8.75, -5.75},
        OutCase{9.15, 4.0, kNoTeam, msg::COMMAND_GOALKICK, 1, 8.25, 1.75},
        // goal line at -x (team 0 defends)
        OutCase{-9.2, -2.0, 1, msg::COMMAND_GOALKICK, 0, -8.25, -1.75},
        OutCase{-9.2, 3.0, 0, msg::COMMAND_CORNER, 1, -8.75, 5.75},
        // beyond both lines: the one it is farther beyond
        OutCase{9.15, 6.3, 0, msg::COMMAND_THROWIN, 1, 8.75, 5.75},
        OutCase{9.3, 6.15, 0, msg::COMMAND_GOALKICK, 1, 8.25, 1.75}));

TEST(ArbiterStuck, BallThatBarelyMovesForEightSecondsIsDropped) {
  Field f;
  test::startPlaying(f);
  const std::int64_t start = f.calls.back().sim_time_ns();
  const std::size_t from = f.calls.size();
  f.ball_x = 8.9;
  f.ball_y = 5.9;  // first sample of play still had the ball at the centre: the anchor moves here
  f.run(7.9);
  EXPECT_EQ(f.calls.size(), from);
  f.ball_x = 8.95;  // 5 cm: still stuck
  ASSERT_TRUE(f.runUntil(msg::COMMAND_STOP, 1.0));
  EXPECT_EQ(f.calls.back().sim_time_ns(), start + test::kTickNs + 8 * kS);
  ASSERT_TRUE(f.runUntil(msg::COMMAND_START));
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, msg::COMMAND_DROP_BALL, msg::COMMAND_START}));
  EXPECT_EQ(f.calls[from + 1].target_team(), kNoTeam);
  EXPECT_NEAR(f.placements.back().position().x(), 8.5, 1e-12);  // 0.5 m inside the lines
  EXPECT_NEAR(f.placements.back().position().y(), 5.5, 1e-12);
}

TEST(ArbiterStuck, MovingBallIsNotStuck) {
  Field f;
  test::startPlaying(f);
  const std::size_t from = f.calls.size();
  for (int i = 0; i < 1000; ++i) {  // 20 s, 1.5 m/s back and forth
    f.ball_x = (i / 100) % 2 == 0 ? -2.0 + 0.03 * (i % 100) : 1.0 - 0.03 * (i % 100);
    f.tick();
  }
  EXPECT_EQ(f.calls.size(), from);
}

TEST(ArbiterStuck, ScrumOfTwoOpposingRobotsIsDroppedAfterScrumSeconds) {
  Field f;
  test::startPlaying(f);
  const std::size_t from = f.calls.size();
  f.bots[1] = {0, 2, -0.35, 0.0, 0.0, 0.0, true};
  f.bots[3] = {1, 2, 0.35, 0.0};
  for (int i = 0; i < 150; ++i) {  // the ball jiggles between them: not stuck by distance
    f.ball_x = i % 2 == 0 ? -0.06 : 0.06;
    f.tick();
  }
  EXPECT_EQ(f.calls.size(), from);
  f.tick();
  ASSERT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP}));
  ASSERT_TRUE(f.runUntil(msg::COMMAND_DROP_BALL));
  EXPECT_NEAR(f.placements.back().position().x(), 0.06, 1e-12);
}

TEST(ArbiterStuck, TwoRobotsOfOneTeamAreNoScrum) {
  Field f;
  test::startPlaying(f);
  const std::size_t from = f.calls.size();
  f.bots[0] = {0, 1, 0.4, 0.0};
  f.bots[1] = {0, 2, -0.4, 0.0};
  for (int i = 0; i < 300; ++i) {
    f.ball_x = i % 2 == 0 ? -0.06 : 0.06;
    f.tick();
  }
  EXPECT_EQ(f.calls.size(), from);
}

ArbiterConfig shortHalves(int halves) {
  ArbiterConfig c;
  c.half_minutes = 0.1;  // 6 s
  c.halves = halves;
  return c;
}

TEST(ArbiterHalves, HalfTimeSecondHalfAndEndGameInOrder) {
  Field f(shortHalves(2));
  ASSERT_TRUE(f.runUntil(msg::COMMAND_GAME_OVER, 60.0));
  const Cmds expected{msg::COMMAND_KICKOFF,   msg::COMMAND_FIRST_HALF, msg::COMMAND_START,
                      msg::COMMAND_STOP,      msg::COMMAND_HALF_TIME,  msg::COMMAND_KICKOFF,
                      msg::COMMAND_SECOND_HALF, msg::COMMAND_START,    msg::COMMAND_STOP,
                      msg::COMMAND_END_GAME,  msg::COMMAND_GAME_OVER};
  ASSERT_EQ(f.commands(), expected);
  EXPECT_EQ(f.calls[0].target_team(), 0);
  EXPECT_EQ(f.calls[5].target_team(), 1);
  EXPECT_EQ(f.calls[3].sim_time_ns(), 3 * kS + 6 * kS);   // 6 s after the first START
  EXPECT_EQ(f.calls[5].sim_time_ns(), 9 * kS + 2 * kS);   // half_break_s
  EXPECT_EQ(f.calls[7].sim_time_ns(), 12 * kS);           // positioned 1 s later
  EXPECT_EQ(f.calls[8].sim_time_ns(), 18 * kS);
  for (std::size_t i = 0; i < f.calls.size(); ++i) EXPECT_EQ(f.calls[i].seq(), i + 1);
  EXPECT_EQ(f.placements.size(), 2u);  // both kick-offs at the centre
  EXPECT_TRUE(f.reports.back().finished());
  EXPECT_EQ(f.reports.back().stage(), msg::STAGE_POST_GAME);
  EXPECT_EQ(f.arbiter.phase(), Phase::kFinished);
  f.run(5.0);  // nothing more after the end, reports go on
  EXPECT_EQ(f.calls.size(), expected.size());
  EXPECT_TRUE(f.reports.back().finished());
}

TEST(ArbiterHalves, StagesFollowTheCalls) {
  Field f(shortHalves(2));
  ASSERT_TRUE(f.runUntil(msg::COMMAND_HALF_TIME));
  EXPECT_EQ(f.arbiter.report().stage(), msg::STAGE_HALF_TIME);
  EXPECT_FALSE(f.arbiter.report().finished());
  ASSERT_TRUE(f.runUntil(msg::COMMAND_SECOND_HALF));
  EXPECT_EQ(f.arbiter.report().stage(), msg::STAGE_SECOND_HALF);
}

TEST(ArbiterHalves, OneHalfEndsAfterTheFirst) {
  Field f(shortHalves(1));
  ASSERT_TRUE(f.runUntil(msg::COMMAND_GAME_OVER, 60.0));
  EXPECT_EQ(f.commands(), (Cmds{msg::COMMAND_KICKOFF, msg::COMMAND_FIRST_HALF, msg::COMMAND_START,
                                msg::COMMAND_STOP, msg::COMMAND_END_GAME, msg::COMMAND_GAME_OVER}));
  EXPECT_TRUE(f.arbiter.report().finished());
}

TEST(ArbiterHalves, HalfEndingDuringAStoppageGivesNoSecondStop) {
  Field f(shortHalves(2));
  test::startPlaying(f);
  f.run(5.98 - 0.02);
  const std::size_t from = f.calls.size();
  f.tick({test::event(msg::SIM_EVENT_GOAL, -9.3, 0.0, 1, 1, -1)});  // 5.98 s into the half
  f.tick();                                                        // 6.00 s: the half is over
  EXPECT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, msg::COMMAND_GOAL, msg::COMMAND_HALF_TIME}));
  ASSERT_TRUE(f.runUntil(msg::COMMAND_SECOND_HALF));
  EXPECT_EQ(f.commands(from), (Cmds{msg::COMMAND_STOP, msg::COMMAND_GOAL, msg::COMMAND_HALF_TIME,
                                    msg::COMMAND_KICKOFF, msg::COMMAND_SECOND_HALF}));
  EXPECT_EQ(f.calls[from + 3].target_team(), 1);  // the second half's kick-off, not the goal's (0)
}

TEST(ArbiterHalves, HalfLengthCountsFromTheFirstStartIncludingStoppages) {
  Field f(shortHalves(2));
  test::startPlaying(f);  // START at 3 s
  f.run(1.0);
  f.tick({test::event(msg::SIM_EVENT_BALL_OUT, 0.0, 6.3, 0)});  // a 2 s stoppage
  ASSERT_TRUE(f.runUntil(msg::COMMAND_HALF_TIME));
  EXPECT_EQ(f.calls.back().sim_time_ns(), 9 * kS);
}

}  // namespace
}  // namespace omni::arbiter

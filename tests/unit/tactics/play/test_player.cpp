// Player: the composed play mode through its message interface, on core's robot model in
// closed loop — no referee and STOP stand still (within 1 s), kick-offs for both sides, the
// penalties, random inputs within the wheel limit, bad inputs dropped and counted.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "play_fixtures.hpp"
#include "tactics/play/player.hpp"
#include "tactics/tactics.hpp"

namespace omni::tactics::play {
namespace {

using testing::kTick;

std::uint64_t counter(const frame::HealthStats& h, std::string_view name) {
  return h.snapshot(0).counter(name);
}

// Robots of one team on the robot model, each with its Player, sharing their states as
// comm_server would (every cycle here), with the other robots as obstacles.
struct Team {
  Team(int team, const std::vector<std::pair<int, core::Pose2>>& robots) : team(team) {
    for (const auto& [id, pose] : robots) {
      members.push_back(std::make_unique<Member>(team, id, pose));
    }
  }

  struct Member {
    Member(int team, int id, const core::Pose2& pose)
        : id(id), health("tactics"), player(testing::params(team, id), health), robot(pose) {}
    int id;
    frame::HealthStats health;
    Player player;
    RobotPlant robot;
    msg::Role role = msg::ROLE_NONE;
    std::optional<msg::DriveCommand> drive;
    std::optional<msg::TeamIntent> intent;
  };

  void referee(const msg::RefereeState& s) {
    for (auto& m : members) ASSERT_FALSE(m->player.updateReferee(s));
  }

  void step(std::int64_t k, const std::optional<Vec2>& ball) {
    const std::int64_t stamp = (k + 1) * kTick;
    for (auto& m : members) {
      std::vector<testing::Obstacle> obstacles;
      for (auto& o : members) {
        if (o.get() == m.get()) continue;
        obstacles.push_back({o->robot.pose().x, o->robot.pose().y, 0.25});
        ASSERT_FALSE(m->player.updateMate(
            testing::mate(team, o->id, stamp - kTick, o->robot.pose(), o->role)));
      }
      const Vec2 b = ball.value_or(Vec2::Zero());
      const PlayerOutput out = m->player.step(
          testing::world(stamp, m->robot.pose(), team, m->id, ball ? &b : nullptr, Vec2::Zero(),
                         obstacles));
      ASSERT_TRUE(out.drive);
      EXPECT_TRUE(out.rejected.empty());
      m->drive = out.drive;
      if (out.intent) m->intent = out.intent;
      m->role = m->player.role();
    }
    for (auto& m : members) m->robot.drive(*m->drive);
  }

  int team;
  std::vector<std::unique_ptr<Member>> members;
};

TEST(Player, WithoutARefereeEveryRobotStandsStill) {
  Team t(0, {{1, {-8.6, 0.0, 0.0}}, {2, {-2.0, 1.0, 0.0}}});
  for (int k = 0; k < 100; ++k) {
    t.step(k, Vec2(1.0, 1.0));
    for (auto& m : t.members) {
      EXPECT_EQ(testing::speedOf(*m->drive), 0.0);
      EXPECT_EQ(m->drive->omega(), 0.0);
      EXPECT_EQ(m->drive->kick_strength(), 0);
    }
  }
  EXPECT_EQ(t.members[0]->player.playState().phase, Phase::kStopped);
}

TEST(Player, StopBringsARunningRobotToAStandstillWithinOneSecond) {
  Team t(0, {{2, {-4.0, 0.0, 0.0}}});
  t.referee(testing::referee(msg::COMMAND_START, msg::NO_TEAM, 1));
  std::int64_t k = 0;
  for (; k < 100; ++k) t.step(k, Vec2(4.0, 2.0));  // chasing the ball
  const double running = testing::speedOf(*t.members[0]->drive);
  ASSERT_GT(running, 1.0);
  t.referee(testing::referee(msg::COMMAND_STOP, msg::NO_TEAM, 2));
  const std::int64_t stop_stamp = (k + 1) * kTick;
  double previous = running;
  std::optional<std::int64_t> still_at;
  for (int n = 0; n < 100; ++n, ++k) {
    t.step(k, Vec2(4.0, 2.0));
    const msg::DriveCommand& d = *t.members[0]->drive;
    EXPECT_LE(testing::speedOf(d), previous + 1e-12);
    previous = testing::speedOf(d);
    if (!still_at && previous == 0.0 && d.omega() == 0.0) still_at = d.stamp_ns();
    if (still_at) {
      EXPECT_EQ(previous, 0.0);
      EXPECT_EQ(d.omega(), 0.0);
    }
  }
  ASSERT_TRUE(still_at);
  EXPECT_LE(*still_at - stop_stamp, 1'000'000'000);
}

TEST(Player, OpponentKickOffEveryRoleKeepsThreeMetresFromTheBall) {
  // Team 0 with robots right next to the centre spot; team 1 takes the kick-off.
  Team t(0, {{1, {-8.6, 0.0, 0.0}}, {2, {-0.6, 0.3, 0.0}}, {3, {-1.0, -1.2, 0.0}},
             {4, {-2.5, 2.0, 0.0}}});
  t.referee(testing::referee(msg::COMMAND_KICKOFF, 1, 1));
  const Vec2 ball = Vec2::Zero();
  for (int k = 0; k < 500; ++k) {
    t.step(k, ball);
    if (std::getenv("PLAY_TRACE") && k % 20 == 0) {
      for (auto& m : t.members) {
        std::printf("k %d robot %d role %d at %.2f %.2f th %.2f target %.2f %.2f v %.2f %.2f w %.2f\n", k, m->id, m->role,
                    m->robot.pose().x, m->robot.pose().y, m->robot.pose().theta, m->intent->target().x(),
                    m->intent->target().y(), m->drive->vx(), m->drive->vy(), m->drive->omega());
      }
    }
    for (auto& m : t.members) {
      ASSERT_TRUE(m->intent);
      const Vec2 target(m->intent->target().x(), m->intent->target().y());
      EXPECT_GE(target.norm(), 3.0) << "robot " << m->id << " role " << m->role;
      EXPECT_LE(target.x(), 0.0) << "robot " << m->id;  // the own half
    }
  }
  for (auto& m : t.members) {
    EXPECT_GE(m->robot.pose().position().norm(), 3.0)
        << "robot " << m->id << " at " << m->robot.pose().position().transpose() << " target "
        << m->intent->target().x() << ", " << m->intent->target().y() << " speed "
        << testing::speedOf(*m->drive) << " omega " << m->drive->omega();
    EXPECT_NE(m->role, msg::ROLE_NONE);
  }
  EXPECT_EQ(t.members[0]->role, msg::ROLE_GOALKEEPER);
}

TEST(Player, OwnKickOffTheTakerGoesBehindTheBallThenToIt) {
  // Team 1 attacks −x: behind the ball is the +x side.
  Team t(1, {{2, {2.5, 1.5, 0.0}}, {3, {4.0, -2.0, 0.0}}});
  t.referee(testing::referee(msg::COMMAND_KICKOFF, 1, 1));
  const Vec2 ball = Vec2::Zero();
  std::int64_t k = 0;
  for (; k < 400; ++k) t.step(k, ball);
  Team::Member* taker = nullptr;
  for (auto& m : t.members) {
    if (m->role == msg::ROLE_ATTACKER) taker = m.get();
  }
  ASSERT_NE(taker, nullptr);
  const core::Pose2 waiting = taker->robot.pose();
  EXPECT_NEAR(waiting.position().norm(), t.members[0]->player.params().set_piece_behind, 0.1);
  EXPECT_GT(waiting.x, 0.3);
  EXPECT_NEAR(core::angleDiff(waiting.theta, std::numbers::pi), 0.0, 0.15);
  for (auto& m : t.members) EXPECT_GE(m->robot.pose().x, 0.0) << m->id;  // own half
  t.referee(testing::referee(msg::COMMAND_START, msg::NO_TEAM, 2));
  bool reached = false;
  for (int n = 0; n < 250 && !reached; ++n, ++k) {
    t.step(k, ball);
    reached = taker->robot.pose().position().norm() < t.members[0]->player.params().ball_distance + 0.05;
  }
  EXPECT_TRUE(reached);
  EXPECT_EQ(taker->player.playState().piece, SetPiece::kKickOff);  // pending until it is played
}

TEST(Player, ARedCardedRobotStandsStillWhileTheOthersPlay) {
  Team t(0, {{2, {-3.0, 0.0, 0.0}}, {3, {-3.0, 2.0, 0.0}}});
  msg::RefereeState s = testing::referee(msg::COMMAND_START, msg::NO_TEAM, 1);
  msg::RobotPenalty red;
  red.team(0);
  red.robot(3);
  red.red_card(true);
  s.penalties({red});
  t.referee(s);
  for (int k = 0; k < 50; ++k) t.step(k, Vec2(2.0, 0.0));
  EXPECT_EQ(testing::speedOf(*t.members[1]->drive), 0.0);
  EXPECT_GT(testing::speedOf(*t.members[0]->drive), 0.3);
  EXPECT_EQ(t.members[0]->role, msg::ROLE_ATTACKER);
}

TEST(Player, EveryCommandStaysWithinTheWheelLimitForRandomInputs) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> x(-11.0, 11.0), y(-8.0, 8.0), a(-4.0, 4.0), v(-6.0, 6.0);
  std::uniform_int_distribution<int> command(0, static_cast<int>(msg::COMMAND_WELCOME));
  std::uniform_int_distribution<int> coin(0, 3);
  for (int robot = 1; robot <= 3; ++robot) {
    frame::HealthStats health("tactics");
    const PlayParams p = testing::params(robot % 2, robot);
    Player player(p, health);
    std::uint32_t counter_value = 0;
    for (int k = 0; k < 3000; ++k) {
      if (coin(rng) == 0) {
        const std::uint8_t target = coin(rng) == 0 ? msg::NO_TEAM : static_cast<std::uint8_t>(coin(rng) % 2);
        player.updateReferee(testing::referee(static_cast<msg::RefereeCommand>(command(rng)),
                                              target, ++counter_value, coin(rng) != 0));
      }
      const std::int64_t stamp = (k + 1) * kTick;
      for (int mate = 1; mate <= 4; ++mate) {
        if (mate == robot || coin(rng) == 0) continue;
        player.updateMate(testing::mate(p.team, mate, stamp, {x(rng), y(rng), a(rng)},
                                        static_cast<msg::Role>(coin(rng))));
      }
      std::vector<testing::Obstacle> obstacles;
      for (int o = coin(rng); o > 0; --o) obstacles.push_back({x(rng), y(rng), 0.25});
      const Vec2 ball(x(rng), y(rng));
      const PlayerOutput out = player.step(testing::world(
          stamp, {x(rng), y(rng), a(rng)}, p.team, robot, coin(rng) ? &ball : nullptr,
          Vec2(v(rng), v(rng)), obstacles));
      ASSERT_TRUE(out.drive);
      ASSERT_TRUE(testing::withinWheelLimit(*out.drive, p.geometry)) << k;
      EXPECT_LE(out.drive->kick_strength(), msg::KICK_MAX);
      EXPECT_EQ(out.drive->seq(), static_cast<std::uint32_t>(k + 1));
    }
    EXPECT_EQ(counter(health, tactics::kUnsafeCommands), 0u);
  }
}

TEST(Player, BadInputsAreDroppedCountedAndChangeNothing) {
  frame::HealthStats health("tactics");
  Player player(testing::params(0, 2), health);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ASSERT_FALSE(player.updateReferee(testing::referee(msg::COMMAND_START, msg::NO_TEAM, 1)));
  ASSERT_EQ(player.playState().phase, Phase::kPlaying);

  // Referee: unknown command, unknown stage, bad target slot, bad penalty.
  msg::RefereeState bad = testing::referee(static_cast<msg::RefereeCommand>(200), 0, 2);
  EXPECT_TRUE(player.updateReferee(bad));
  bad = testing::referee(msg::COMMAND_STOP, 0, 3);
  bad.stage(static_cast<msg::RefereeStage>(77));
  EXPECT_TRUE(player.updateReferee(bad));
  bad = testing::referee(msg::COMMAND_STOP, 7, 4);
  EXPECT_TRUE(player.updateReferee(bad));
  bad = testing::referee(msg::COMMAND_STOP, 0, 5);
  msg::RobotPenalty p;
  p.team(4);
  p.robot(1);
  bad.penalties({p});
  EXPECT_TRUE(player.updateReferee(bad));
  EXPECT_EQ(player.playState().phase, Phase::kPlaying);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 4u);

  // Team mates: NaN pose, the own number, another team, a stale state.
  EXPECT_TRUE(player.updateMate(testing::mate(0, 3, kTick, {nan, 0.0, 0.0})));
  EXPECT_TRUE(player.updateMate(testing::mate(0, 2, kTick, {1.0, 0.0, 0.0})));
  EXPECT_TRUE(player.updateMate(testing::mate(1, 3, kTick, {1.0, 0.0, 0.0})));
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 7u);
  EXPECT_FALSE(player.updateMate(testing::mate(0, 3, 5 * kTick, {1.0, 0.0, 0.0})));
  EXPECT_TRUE(player.updateMate(testing::mate(0, 3, 4 * kTick, {1.0, 0.0, 0.0})));
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 1u);

  // World models: NaN pose, another robot, NaN ball, negative obstacle radius, stamp going back.
  const Vec2 ball(1.0, 0.0);
  EXPECT_TRUE(player.step(testing::world(kTick, {0, 0, 0}, 0, 2, &ball)).drive);
  msg::WorldModel w = testing::world(2 * kTick, {nan, 0, 0}, 0, 2, &ball);
  EXPECT_FALSE(player.step(w).drive);
  EXPECT_FALSE(player.step(testing::world(2 * kTick, {0, 0, 0}, 0, 3, &ball)).drive);
  w = testing::world(2 * kTick, {0, 0, 0}, 0, 2, &ball);
  w.ball().velocity().x(nan);
  EXPECT_FALSE(player.step(w).drive);
  EXPECT_FALSE(player.step(testing::world(2 * kTick, {0, 0, 0}, 0, 2, &ball, Vec2::Zero(),
                                          {{1.0, 1.0, -0.1}}))
                   .drive);
  EXPECT_FALSE(player.step(testing::world(kTick, {0, 0, 0}, 0, 2, &ball)).drive);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 12u);
  const PlayerOutput good = player.step(testing::world(2 * kTick, {0, 0, 0}, 0, 2, &ball));
  ASSERT_TRUE(good.drive);
  EXPECT_EQ(good.drive->seq(), 2u);  // the dropped ones took no number
}

TEST(Player, AnImplausibleBallEstimateIsTakenAsNoBall) {
  frame::HealthStats health("tactics");
  Player player(testing::params(0, 2), health);
  player.updateReferee(testing::referee(msg::COMMAND_START, msg::NO_TEAM, 1));
  const Vec2 ghost(7291.0, 0.0);  // a diverged tracker
  for (int k = 0; k < 20; ++k) {
    const PlayerOutput out = player.step(testing::world((k + 1) * kTick, {0, 0, 0}, 0, 2, &ghost));
    ASSERT_TRUE(out.drive);
    EXPECT_EQ(testing::speedOf(*out.drive), 0.0);  // searching: turning on the spot
    if (out.intent) {
      EXPECT_NEAR(out.intent->target().x(), 0.0, 1e-9);
    }
  }
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0u);  // a plausibility matter, not bad input
}

TEST(Player, TeamIntentCarriesRoleIntentionAndTargetAtTenHertz) {
  frame::HealthStats health("tactics");
  Player player(testing::params(0, 2), health);
  player.updateReferee(testing::referee(msg::COMMAND_START, msg::NO_TEAM, 1));
  const Vec2 ball(3.0, 1.0);
  int intents = 0;
  for (int k = 0; k < 50; ++k) {
    const PlayerOutput out = player.step(testing::world((k + 1) * kTick, {0, 0, 0}, 0, 2, &ball));
    if (!out.intent) continue;
    ++intents;
    EXPECT_EQ(out.intent->robot(), 2);
    EXPECT_EQ(out.intent->role(), msg::ROLE_ATTACKER);
    EXPECT_EQ(out.intent->intention(), msg::INTENTION_MOVE);
  }
  EXPECT_EQ(intents, 10);
}

}  // namespace
}  // namespace omni::tactics::play

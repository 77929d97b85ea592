// Attacker: catching the ball from behind (walking round it on the side away from the goal),
// shooting only when aligned with a free goal within range, passing when blocked, and
// dribbling along the planned route with point E (ch. 7.3) in closed loop.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "play_fixtures.hpp"
#include "tactics/play/field_player.hpp"

namespace omni::tactics::play {
namespace {

struct Loop {
  explicit Loop(int team, const core::Pose2& start)
      : params(testing::params(team, 2)),
        attacker(params),
        motion(params),
        navigator(params.field),
        robot(start),
        last(start) {}

  Situation situation(int k) {
    Situation s;
    s.side = Side::ofTeam(params.team);
    s.stamp_ns = k * testing::kTick;
    s.dt = 0.02;
    s.pose = robot.pose();
    s.measured_omega = k == 0 ? 0.0 : core::angleDiff(s.pose.theta, last.theta) / 0.02;
    last = s.pose;
    return s;
  }
  BehaviourOutput act(const Situation& s, bool must_pass = false) {
    BehaviourOutput out = attacker.step(s, {.must_pass = must_pass}, navigator, motion);
    motion.commit(out.command);
    const msg::DriveCommand d = testing::driveOf(out.command.velocity);
    EXPECT_TRUE(testing::withinWheelLimit(d, params.geometry));
    robot.drive(d);
    return out;
  }

  PlayParams params;
  Attacker attacker;
  Motion motion;
  Navigator navigator;
  RobotPlant robot;
  core::Pose2 last;
};

BallView ballAt(const Vec2& p) {
  BallView b;
  b.valid = true;
  b.position = p;
  b.confidence = 0.9;
  return b;
}

// The ball held at E of the current pose.
BallView held(const PlayParams& p, const core::Pose2& pose) {
  return ballAt(pose.position() + core::unitVector(pose.theta) * p.ball_distance);
}

TEST(Attacker, ApproachesTheBallFromTheSideAwayFromTheGoal) {
  for (int team = 0; team < 2; ++team) {
    const double sign = team == 0 ? 1.0 : -1.0;
    // The robot stands between the ball and the goal it attacks, facing the ball.
    Loop loop(team, {sign * 1.5, 0.2, team == 0 ? std::numbers::pi : 0.0});
    const Vec2 ball(0.0, 0.0);
    bool reached = false;
    for (int k = 0; k < 1000 && !reached; ++k) {
      Situation s = loop.situation(k);
      s.ball = ballAt(ball);
      const double d = (s.pose.position() - ball).norm();
      if (sign * (s.pose.x - ball.x()) > -0.2) {
        ASSERT_GT(d, 0.37) << "touched the ball from the goal side at step " << k;
      }
      if (d < loop.params.ball_distance + 0.03) {
        reached = true;
        EXPECT_LT(sign * (s.pose.x - ball.x()), -0.2);
        EXPECT_LT(std::abs(s.pose.y - ball.y()), 0.1);
        EXPECT_LT(std::abs(core::angleDiff(s.pose.theta, team == 0 ? 0.0 : std::numbers::pi)),
                  0.3);
        break;
      }
      loop.act(s);
    }
    EXPECT_TRUE(reached) << "team " << team;
  }
}

TEST(Attacker, NeverApproachesABallAtALineFromInsideTheField) {
  const Side side = Side::ofTeam(1);  // attacks −x
  // At the touch line the approach runs along it; at the end line beside the goal, inwards.
  const Vec2 at_touch = approachDirection(side, {2.0, 5.8});
  EXPECT_LE(at_touch.y(), 1e-12);
  EXPECT_LT(at_touch.x(), 0.0);
  const Vec2 at_end = approachDirection(side, {-8.8, -4.0});
  EXPECT_GE(at_end.x(), -1e-12);
  EXPECT_GT(at_end.y(), 0.0);
  // Away from the lines: straight at the goal.
  const Vec2 free = approachDirection(side, {0.0, 1.0});
  EXPECT_NEAR(free.x(), (Vec2(-9.0, -1.0)).normalized().x(), 1e-12);
  // The taker at a throw-in reaches the ball (the approach point is not clamped off its line).
  Loop loop(1, {1.9, 5.2, 3.0});
  const Vec2 ball(1.43, 5.75);
  bool reached = false;
  for (int k = 0; k < 500 && !reached; ++k) {
    Situation s = loop.situation(k);
    s.ball = ballAt(ball);
    reached = (s.pose.position() - ball).norm() < loop.params.ball_distance + 0.03;
    if (!reached) loop.act(s);
  }
  EXPECT_TRUE(reached);
  EXPECT_GT(loop.robot.pose().x, ball.x());  // it came from the +x side (team 1 attacks −x)
}

TEST(Attacker, ShootsOnlyWhenAlignedWithAFreeGoalWithinRange) {
  const PlayParams p = testing::params(0, 2);
  const auto shoot = [&](const core::Pose2& pose, const std::vector<ObstacleView>& obstacles) {
    Attacker a(p);
    Motion m(p);
    Navigator n(p.field);
    int kick = 0;
    for (int k = 0; k < 3; ++k) {
      Situation s;
      s.side = Side::ofTeam(0);
      s.stamp_ns = (k + 1) * testing::kTick;
      s.dt = 0.02;
      s.pose = pose;
      s.ball = held(p, pose);
      s.obstacles = obstacles;
      kick = std::max(kick, a.step(s, {}, n, m).kick);
    }
    return kick;
  };
  EXPECT_EQ(shoot({5.5, 0.0, 0.0}, {}), p.shoot_strength);
  EXPECT_EQ(shoot({5.5, 0.0, 0.5}, {}), 0);                  // not aligned
  EXPECT_EQ(shoot({5.5, 0.0, std::numbers::pi}, {}), 0);     // facing the own goal
  EXPECT_EQ(shoot({0.0, 0.0, 0.0}, {}), 0);                  // out of range
  const std::vector<ObstacleView> wall{{{8.5, -0.6}, 0.3}, {{8.5, 0.0}, 0.3}, {{8.5, 0.6}, 0.3}};
  EXPECT_EQ(shoot({5.5, 0.0, 0.0}, wall), 0);                // goal blocked
  // One post free: aligned at the free side only.
  const std::vector<ObstacleView> keeper{{{8.6, -0.3}, 0.35}};
  EXPECT_EQ(shoot({5.5, 0.0, 0.0}, keeper), 0);
  const double to_free = std::atan2(0.6, 9.0 - 5.5);
  EXPECT_EQ(shoot({5.5, 0.0, to_free}, keeper), p.shoot_strength);
}

TEST(Attacker, KicksAContestedBallAtItsFrontTowardsTheOpponentHalf) {
  const PlayParams p = testing::params(0, 2);
  const auto poke = [&](double heading, int rival) {
    Attacker a(p);
    Motion m(p);
    Navigator n(p.field);
    Situation s;
    s.side = Side::ofTeam(0);
    s.stamp_ns = testing::kTick;
    s.dt = 0.02;
    s.pose = {-2.0, 0.0, heading};
    s.ball = held(p, s.pose);
    // The rival beside the ball, or right in front of it.
    const Vec2 beside = s.ball.position + core::unitVector(heading + std::numbers::pi / 2) * 0.45;
    const Vec2 ahead = s.ball.position + core::unitVector(heading) * 0.45;
    if (rival == 1) s.obstacles = {{beside, 0.25}};
    if (rival == 2) s.obstacles = {{ahead, 0.25}};
    return a.step(s, {}, n, m).kick;  // first cycle: the ball is not held yet
  };
  EXPECT_EQ(poke(0.0, 1), kPokeStrength);   // facing the opponent goal, rival beside
  EXPECT_EQ(poke(0.0, 0), 0);               // free: catch and dribble instead
  EXPECT_EQ(poke(0.0, 2), 0);               // the rival in front: the kick would hit it
  EXPECT_EQ(poke(std::numbers::pi, 1), 0);  // facing the own goal: never
  EXPECT_EQ(poke(1.2, 1), 0);               // too far off the goal direction
}

TEST(Attacker, PassesToAFreeTeamMateWhenBlocked) {
  Loop loop(0, {0.0, 0.0, 0.0});
  const std::vector<ObstacleView> wall{{{1.0, -0.6}, 0.25}, {{1.0, 0.0}, 0.25}, {{1.0, 0.6}, 0.25}};
  MateView mate;
  mate.robot = 3;
  mate.pose = {-1.5, 3.0, 0.0};
  mate.role = msg::ROLE_SUPPORTER;
  int kick = 0;
  BehaviourOutput out;
  for (int k = 0; k < 300 && kick == 0; ++k) {
    Situation s = loop.situation(k);
    s.ball = held(loop.params, s.pose);
    s.obstacles = wall;
    s.mates = {mate};
    out = loop.act(s);
    kick = out.kick;
    if (k > 1) {
      EXPECT_EQ(out.intention, msg::INTENTION_PASS) << k;
      EXPECT_NEAR((out.target - mate.pose.position()).norm(), 0.0, 1e-9);
    }
  }
  ASSERT_GT(kick, 0);
  EXPECT_LE(kick, loop.params.max_pass_strength);
  const Vec2 to_mate = mate.pose.position() - loop.robot.pose().position();
  EXPECT_NEAR(core::angleDiff(loop.robot.pose().theta, std::atan2(to_mate.y(), to_mate.x())), 0.0,
              0.2);
}

TEST(Attacker, ReceivesABallRollingAtItOnTheTrackFacingIt) {
  Loop loop(0, {0.0, 0.5, 0.0});
  Situation s = loop.situation(0);
  s.ball = ballAt({3.0, 0.0});
  s.ball.velocity = {-2.0, 0.0};
  const BehaviourOutput out = loop.act(s);
  EXPECT_EQ(out.intention, msg::INTENTION_RECEIVE);
  EXPECT_NEAR(out.target.x(), -loop.params.ball_distance, 1e-9);  // E on the track at x = 0
  EXPECT_NEAR(out.target.y(), 0.0, 1e-9);
  // Closed loop: the robot gets onto the track facing the ball, and gives way as it arrives.
  Vec2 ball(3.0, 0.0);
  double speed = 0.0;
  for (int k = 1; k < 150; ++k) {
    ball.x() -= 2.0 * 0.02;
    s = loop.situation(k);
    if ((ball - s.pose.position()).norm() < loop.params.ball_distance + 0.05) break;  // met
    s.ball = ballAt(ball);
    s.ball.velocity = {-2.0, 0.0};
    speed = loop.act(s).command.world.x();
  }
  EXPECT_NEAR(loop.robot.pose().y, 0.0, 0.1);
  EXPECT_NEAR(core::angleDiff(loop.robot.pose().theta, 0.0), 0.0, 0.2);
  EXPECT_LT(speed, -1.0);  // moving with the ball, so it meets the front slowly
}

TEST(Attacker, DribblesPointEAroundAnObstacleTowardsTheGoal) {
  Loop loop(0, {0.0, 0.0, 0.0});
  const std::vector<ObstacleView> obstacle{{{2.5, 0.0}, 0.25}};
  double closest = 1e9;
  int dribbling = 0;
  for (int k = 0; k < 250; ++k) {
    Situation s = loop.situation(k);
    s.ball = held(loop.params, s.pose);  // the dribbler keeps it at E
    s.obstacles = obstacle;
    const BehaviourOutput out = loop.act(s);
    if (out.intention == msg::INTENTION_DRIBBLE) ++dribbling;
    const Vec2 e = s.ball.position;
    closest = std::min(closest, (e - obstacle[0].position).norm());
  }
  EXPECT_GT(dribbling, 200);
  EXPECT_GT(loop.robot.pose().x, 3.0);       // it got past the obstacle, towards +x
  EXPECT_GT(closest, 0.25 + 0.11);           // E (the ball) never touched it
}

}  // namespace
}  // namespace omni::tactics::play

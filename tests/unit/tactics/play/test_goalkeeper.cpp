// Goalkeeper: the ch. 2.2.3 condition-action rules — on the goal line between ball and goal
// centre, intercepting a ball rolling at the goal, clearing a close slow ball, and in closed
// loop on the robot model it stays on its line.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "play_fixtures.hpp"
#include "tactics/play/goalkeeper.hpp"

namespace omni::tactics::play {
namespace {

Situation at(const core::Pose2& pose, const BallView& ball, int team, std::int64_t stamp = 0) {
  Situation s;
  s.side = Side::ofTeam(team);
  s.stamp_ns = stamp;
  s.dt = 0.02;
  s.pose = pose;
  s.ball = ball;
  return s;
}

BallView ballAt(const Vec2& p, const Vec2& v = Vec2::Zero()) {
  BallView b;
  b.valid = true;
  b.position = p;
  b.velocity = v;
  b.confidence = 0.9;
  return b;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

TEST(Goalkeeper, GuardPointIsOnTheLineBetweenBallAndGoalCentre) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-8.0, 8.0), y(-5.5, 5.5);
  for (int team = 0; team < 2; ++team) {
    const PlayParams p = testing::params(team, 1);
    const Goalkeeper keeper(p);
    const Side side = Side::ofTeam(team);
    const Vec2 goal = side.ownGoal();
    for (int k = 0; k < 500; ++k) {
      const Vec2 ball(x(rng), y(rng));
      const Vec2 g = keeper.guardPoint(side, ball);
      EXPECT_NEAR(g.x(), goal.x() + side.sign * kLineOffset, 1e-12);
      EXPECT_LE(std::abs(g.y()), 1.0);
      // Collinear with goal centre and ball unless clamped at a post.
      if (std::abs(g.y()) < 0.85 - 1e-9) {
        EXPECT_NEAR(cross(g - goal, ball - goal), 0.0, 1e-9);
      }
      // Between: on the ball's side of the goal centre.
      EXPECT_GE(g.y() * ball.y(), -1e-12);
    }
  }
}

TEST(Goalkeeper, InterceptsABallRollingAtTheGoal) {
  const PlayParams p = testing::params(0, 1);
  Goalkeeper keeper(p);
  Motion motion(p);
  // Ball at (−5, 2) rolling to (−9, 0.5): crosses the keeper line x = −8.65 near y = 0.63.
  const Vec2 from(-5.0, 2.0), to(-9.0, 0.5);
  const BallView ball = ballAt(from, (to - from).normalized() * 3.0);
  const BehaviourOutput out = keeper.step(at({-8.65, 0.0, 0.0}, ball, 0), motion);
  EXPECT_EQ(keeper.rule(), KeeperRule::kIntercept);
  EXPECT_NEAR(out.target.x(), -8.65, 1e-9);
  const double t = (-8.65 - from.x()) / ball.velocity.x();
  EXPECT_NEAR(out.target.y(), from.y() + ball.velocity.y() * t, 1e-9);
  // A ball rolling away, or wide of the goal, is not intercepted.
  keeper.step(at({-8.65, 0.0, 0.0}, ballAt(from, {3.0, 0.0}), 0), motion);
  EXPECT_NE(keeper.rule(), KeeperRule::kIntercept);
  keeper.step(at({-8.65, 0.0, 0.0}, ballAt(from, Vec2(-4.0, 4.0).normalized() * 3.0), 0), motion);
  EXPECT_NE(keeper.rule(), KeeperRule::kIntercept);
}

TEST(Goalkeeper, ClearsACloseSlowBallAwayFromTheGoal) {
  const PlayParams p = testing::params(1, 1);
  Goalkeeper keeper(p);
  Motion motion(p);
  // Team 1's goal is at +9; the keeper faces −x with the ball at its front.
  const core::Pose2 pose{8.2, 0.0, std::numbers::pi};
  const BallView ball = ballAt({8.2 - p.ball_distance, 0.0});
  const BehaviourOutput out = keeper.step(at(pose, ball, 1, 1'000'000'000), motion);
  EXPECT_EQ(keeper.rule(), KeeperRule::kClear);
  EXPECT_EQ(out.kick, p.clear_strength);
  // No second kick right after.
  EXPECT_EQ(keeper.step(at(pose, ball, 1, 1'020'000'000), motion).kick, 0);
  // A ball far out is guarded, not cleared.
  keeper.step(at(pose, ballAt({2.0, 1.0}), 1), motion);
  EXPECT_EQ(keeper.rule(), KeeperRule::kGuard);
  keeper.step(at(pose, BallView{}, 1), motion);
  EXPECT_EQ(keeper.rule(), KeeperRule::kNoBall);
}

TEST(Goalkeeper, StaysOnItsLineInClosedLoopWhileTheBallMoves) {
  const PlayParams p = testing::params(0, 1);
  Goalkeeper keeper(p);
  Motion motion(p);
  RobotPlant robot({-8.65, 0.0, 0.0});
  core::Pose2 last = robot.pose();
  for (int k = 0; k < 750; ++k) {
    // The ball wanders slowly across the half.
    const double t = k * 0.02;
    // The ball wanders across the half and, for a while, even behind the keeper line.
    const Vec2 ball = k > 600 && k < 650 ? Vec2(-8.9, 0.4)
                                         : Vec2(-3.0 + 2.0 * std::sin(0.3 * t), 4.0 * std::sin(0.5 * t));
    Situation s = at(robot.pose(), ballAt(ball), 0, k * testing::kTick);
    s.measured_omega = k == 0 ? 0.0 : core::angleDiff(s.pose.theta, last.theta) / 0.02;
    last = s.pose;
    const BehaviourOutput out = keeper.step(s, motion);
    motion.commit(out.command);
    robot.drive(testing::driveOf(out.command.velocity));
    EXPECT_LE(std::abs(core::angleDiff(robot.pose().theta, 0.0)), kMaxHeadingOffField + 0.1) << k;
    if (k > 100) {
      EXPECT_NEAR(robot.pose().x, -8.65, 0.15) << k;
      if (k < 600) {
        EXPECT_NEAR(robot.pose().y, keeper.guardPoint(s.side, ball).y(), 0.35) << k;
      }
    }
  }
}

}  // namespace
}  // namespace omni::tactics::play

// The ball: rolling friction, bounces, kicks, goals, outs and the dribbler.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "field_sim/field_simulation.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

using test::quietConfig;
using test::robotAt;

constexpr RobotKey kRobot{0, 1};

std::vector<FieldEvent> eventsOf(const std::vector<FieldEvent>& all, EventKind kind) {
  std::vector<FieldEvent> out;
  std::copy_if(all.begin(), all.end(), std::back_inserter(out),
               [kind](const FieldEvent& e) { return e.kind == kind; });
  return out;
}

// Runs until `done` or `ticks` ticks; collects every event.
template <typename Done>
std::vector<FieldEvent> runCollecting(FieldSimulation& sim, int ticks, Done done,
                                      const std::vector<RobotCommand>& per_tick = {}) {
  std::vector<FieldEvent> events;
  for (int k = 0; k < ticks; ++k) {
    std::vector<RobotCommand> cmds = per_tick;
    for (RobotCommand& c : cmds) c.tick = sim.tick();
    const TickResult& r = sim.step(cmds);
    events.insert(events.end(), r.events.begin(), r.events.end());
    if (done(r)) break;
  }
  return events;
}

TEST(Ball, RollingFrictionStopsItAtVSquaredOverTwoA) {
  FieldSimConfig c = quietConfig();
  c.ball.initial_position = {-5.0, 0.0};
  c.ball.initial_velocity = {2.0, 0.0};
  FieldSimulation sim(c);
  double stop_time = -1.0;
  for (int k = 0; k < 400 && stop_time < 0.0; ++k) {
    if (sim.step({}).ball.velocity.norm() == 0.0) stop_time = sim.time();
  }
  const double a = c.ball.rolling_deceleration;
  EXPECT_NEAR(sim.latest().ball.position.x() + 5.0, 2.0 * 2.0 / (2.0 * a), 1e-6);
  EXPECT_NEAR(sim.latest().ball.position.y(), 0.0, 1e-12);
  EXPECT_NEAR(stop_time, 2.0 / a, 0.02 + 1e-9);  // within the tick it stopped in
  // And it stays.
  const Vec2 rest = sim.latest().ball.position;
  EXPECT_EQ(test::runIdle(sim, 10).ball.position, rest);
}

TEST(Ball, BouncesOffTheBorderWallWithRestitution) {
  FieldSimConfig c = quietConfig();
  c.ball.rolling_deceleration = 0.0;
  c.ball.initial_position = {8.0, 4.0};  // beside the goal; the wall is at x = 10
  c.ball.initial_velocity = {3.0, 0.5};
  FieldSimulation sim(c);
  test::runIdle(sim, 60);  // 1.2 s: hits the wall after ≈ 0.6 s
  const BallTruth& b = sim.latest().ball;
  EXPECT_NEAR(b.velocity.x(), -c.ball.wall_restitution * 3.0, 1e-9);
  EXPECT_NEAR(b.velocity.y(), 0.5, 1e-9);  // tangential part kept
  EXPECT_LT(b.position.x(), 10.0 - c.ball.radius);
}

TEST(Ball, BouncesOffARobot) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
  c.ball.rolling_deceleration = 0.0;
  c.ball.initial_position = {-1.5, 0.0};  // behind the robot (it faces +x)
  c.ball.initial_velocity = {2.0, 0.0};
  FieldSimulation sim(c);
  test::runIdle(sim, 50);
  const BallTruth& b = sim.latest().ball;
  EXPECT_NEAR(b.velocity.x(), -c.ball.robot_restitution * 2.0, 1e-9);
  EXPECT_NEAR(b.velocity.y(), 0.0, 1e-9);
  EXPECT_LT(b.position.x(), -(c.body.radius + c.ball.radius));
  ASSERT_TRUE(b.last_touch.has_value());
  EXPECT_EQ(*b.last_touch, kRobot);
}

TEST(Ball, KickGivesTheMappedSpeedAlongTheHeading) {
  for (int strength : {1, 64, 128}) {
    const double heading = 1.0;
    FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, heading)});
    c.ball.rolling_deceleration = 0.0;
    FieldSimulation sim(c);
    // Ball resting in the indentation: 0.25 + 0.11 − 0.22/3 from the centre.
    const double floor = 0.25 + 0.11 - 0.22 / 3.0;
    sim.placeBall(floor * core::unitVector(heading));
    const TickResult& r = sim.step({test::drive(kRobot, 0, 0.0, 0.0, 0.0, strength)});
    const double expected = 10.0 * strength / 128.0;
    const auto kicks = eventsOf(r.events, EventKind::kKick);
    ASSERT_EQ(kicks.size(), 1u) << strength;
    EXPECT_NEAR(kicks[0].kick_speed, expected, 1e-12);
    EXPECT_EQ(kicks[0].kick_strength, strength);
    EXPECT_NEAR(r.ball.velocity.norm(), expected, 1e-9);
    EXPECT_NEAR(std::atan2(r.ball.velocity.y(), r.ball.velocity.x()), heading, 1e-9);
    EXPECT_FALSE(r.ball.held_by.has_value());
  }
}

TEST(Ball, NoKickWhenTheBallIsOutOfReach) {
  FieldSimulation sim(quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)}));
  sim.placeBall({0.5, 0.0});  // 0.14 m beyond the front surface
  const TickResult& r = sim.step({test::drive(kRobot, 0, 0.0, 0.0, 0.0, 127)});
  EXPECT_TRUE(eventsOf(r.events, EventKind::kKick).empty());
  EXPECT_EQ(r.ball.velocity, Vec2::Zero());
  sim.placeBall({0.0, 0.4});  // beside the robot, not in front
  EXPECT_TRUE(eventsOf(sim.step({test::drive(kRobot, 1, 0.0, 0.0, 0.0, 127)}).events,
                       EventKind::kKick).empty());
}

TEST(Ball, KickIsNotRepeatedByAHeldCommand) {
  FieldSimulation sim(quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)}));
  sim.placeBall({0.6, 0.0});
  sim.step({test::drive(kRobot, 0, 0.0, 0.0, 0.0, 100)});  // out of reach: nothing
  sim.placeBall({0.25 + 0.11 - 0.22 / 3.0, 0.0});
  const TickResult& r = sim.step({});  // held command, its kick dropped
  EXPECT_EQ(r.robots[0].source, CommandSource::kHeld);
  EXPECT_TRUE(eventsOf(r.events, EventKind::kKick).empty());
}

TEST(Ball, GoalBetweenThePostsNotOutsideThem) {
  const double half_length = 9.0;
  struct Case {
    Vec2 start;
    Vec2 velocity;
    int side;  // 0: expect an out, not a goal
  };
  const Case cases[] = {{{7.0, 0.3}, {3.0, 0.0}, 1},
                        {{-7.0, -0.7}, {-3.0, 0.0}, -1},
                        {{7.0, 1.3}, {3.0, 0.0}, 0},  // 0.3 m outside the post (goal 2 m)
                        {{-7.0, -1.5}, {-3.0, 0.0}, 0}};
  for (const Case& k : cases) {
    FieldSimConfig c = quietConfig();
    c.ball.initial_position = k.start;
    c.ball.initial_velocity = k.velocity;
    FieldSimulation sim(c);
    const auto events = runCollecting(sim, 150, [](const TickResult&) { return false; });
    const auto goals = eventsOf(events, EventKind::kGoal);
    const auto outs = eventsOf(events, EventKind::kBallOut);
    if (k.side != 0) {
      ASSERT_EQ(goals.size(), 1u) << k.start.transpose();
      EXPECT_EQ(goals[0].goal_side, k.side);
      EXPECT_TRUE(outs.empty());
      // The whole ball is over the line when the goal is flagged.
      EXPECT_GT(std::abs(goals[0].position.x()), half_length + c.ball.radius);
      EXPECT_LT(std::abs(goals[0].position.x()), half_length + c.ball.radius + 0.05);
      // And the net keeps it.
      EXPECT_LT(std::abs(sim.latest().ball.position.x()), half_length + c.field.goal_depth);
    } else {
      EXPECT_TRUE(goals.empty()) << k.start.transpose();
      ASSERT_EQ(outs.size(), 1u) << k.start.transpose();
    }
  }
}

TEST(Ball, OutEventNamesTheLastTouch) {
  FieldSimConfig c = quietConfig({robotAt(1, 4, 0.0, 0.0, std::numbers::pi / 2)});
  FieldSimulation sim(c);
  sim.placeBall({0.0, 0.25 + 0.11 - 0.22 / 3.0});
  std::vector<RobotCommand> kick = {test::drive({1, 4}, 0, 0.0, 0.0, 0.0, 127)};
  auto events = runCollecting(sim, 1, [](const TickResult&) { return false; }, kick);
  auto more = runCollecting(sim, 100, [](const TickResult& r) {
    return std::any_of(r.events.begin(), r.events.end(),
                       [](const FieldEvent& e) { return e.kind == EventKind::kBallOut; });
  });
  events.insert(events.end(), more.begin(), more.end());
  const auto outs = eventsOf(events, EventKind::kBallOut);
  ASSERT_EQ(outs.size(), 1u);
  ASSERT_TRUE(outs[0].last_touch.has_value());
  EXPECT_EQ(*outs[0].last_touch, (RobotKey{1, 4}));
  EXPECT_GT(outs[0].position.y(), 6.0 + c.ball.radius);  // over the touch line at y = 6
}

TEST(Dribbler, CatchesASlowBallAndBouncesAFastOne) {
  for (double speed : {0.3, 3.0}) {
    FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
    c.ball.rolling_deceleration = 0.0;
    c.ball.initial_position = {1.0, 0.0};
    c.ball.initial_velocity = {-speed, 0.0};
    FieldSimulation sim(c);
    test::runIdle(sim, 150);
    const BallTruth& b = sim.latest().ball;
    if (speed < c.body.capture_speed) {
      ASSERT_TRUE(b.held_by.has_value());
      EXPECT_EQ(b.velocity, Vec2::Zero());
      EXPECT_NEAR(b.position.x(), 0.25 + 0.11 - 0.22 / 3.0, 1e-9);  // in the indentation
    } else {
      EXPECT_FALSE(b.held_by.has_value());
      EXPECT_NEAR(b.velocity.x(), c.ball.robot_restitution * speed, 1e-9);
    }
  }
}

TEST(Dribbler, HoldsTheBallWhilePushingAndLosesItWhenBrakingHard) {
  FieldSimulation sim(quietConfig({robotAt(0, 1, -3.0, 0.0, 0.0)}));
  const double floor = 0.25 + 0.11 - 0.22 / 3.0;
  sim.placeBall({-3.0 + floor, 0.0});
  // Gentle start: the plant accelerates at ≈ 6.9 m/s² × 0.5 m/s, but pushing is unlimited.
  const TickResult& pushing = test::runConstant(sim, {kRobot}, 0.5, 0.0, 0.0, 100);
  ASSERT_TRUE(pushing.ball.held_by.has_value());
  const Pose2& pose = pushing.robots[0].pose;
  EXPECT_NEAR((pushing.ball.position - pose.position()).norm(), floor, 1e-9);
  EXPECT_NEAR(pushing.ball.velocity.x(), 0.5, 0.01);
  // Stop: the robot brakes at several m/s², far more than the carpet brakes the ball
  // (0.4 m/s²) plus the pad's pull (0.3 m/s²): the ball rolls off forwards.
  const TickResult& braking = test::runConstant(sim, {kRobot}, 0.0, 0.0, 0.0, 50);
  EXPECT_FALSE(braking.ball.held_by.has_value());
  const double gap = (braking.ball.position - braking.robots[0].pose.position()).x() - floor;
  EXPECT_GT(gap, 0.05);
}

TEST(Dribbler, SlowTurnKeepsTheBallFastSpinLosesIt) {
  for (double omega : {0.5, 6.0}) {
    FieldSimulation sim(quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)}));
    sim.placeBall({0.25 + 0.11 - 0.22 / 3.0, 0.0});
    test::runIdle(sim, 1);  // settles into the hold
    ASSERT_TRUE(sim.latest().ball.held_by.has_value());
    // Ramp the turn rate up over 1 s, then keep it for 1 s: the angular acceleration stays
    // small, so what matters is the centripetal pull ω²·0.29 m the pad must supply:
    // 0.07 m/s² at 0.5 rad/s is within its grip (0.3 m/s²), 10 m/s² at 6 rad/s is not.
    for (int k = 1; k <= 100; ++k) {
      const double w = omega * std::min(1.0, k / 50.0);
      sim.step({test::drive(kRobot, sim.tick(), 0.0, 0.0, w)});
    }
    EXPECT_EQ(sim.latest().ball.held_by.has_value(), omega < 1.0) << omega;
    EXPECT_GT(std::abs(sim.latest().robots[0].velocity.z()), 0.9 * omega);
  }
}

}  // namespace
}  // namespace omni::field_sim

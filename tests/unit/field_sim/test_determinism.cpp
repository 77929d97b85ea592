// Same seed → bit-identical ground truth and sensor output; another seed → other noise on the
// same physics.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "field_sim/field_simulation.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

using test::robotAt;

FieldSimConfig busyField(std::uint64_t seed) {
  FieldSimConfig c;
  c.seed = seed;
  // Robots 0/1 and 0/2 start touching, so contact events happen for sure.
  c.robots = {robotAt(0, 1, -2.0, 0.0, 0.0), robotAt(0, 2, -1.6, 0.1, 1.0, true),
              robotAt(1, 1, 2.0, -1.0, 3.0)};
  ObstacleConfig line;
  line.motion = ObstacleMotion::kLinear;
  line.position = {0.0, -3.0};
  line.end = {0.0, 3.0};
  line.speed = 0.8;
  ObstacleConfig circle;
  circle.motion = ObstacleMotion::kCircular;
  circle.position = {3.0, 2.0};
  circle.track_radius = 1.0;
  circle.angular_speed = 0.5;
  c.obstacles = {line, circle};
  c.ball.initial_position = {0.5, 0.2};
  c.ball.initial_velocity = {-1.0, 0.3};
  c.sensors.ball.false_positive_rate = 0.3;
  return c;
}

std::vector<TickResult> run(const FieldSimConfig& c, int ticks) {
  FieldSimulation sim(c);
  std::mt19937_64 rng(99);  // the robots' "behaviour", the same in every run
  std::uniform_real_distribution<double> v(-2.0, 2.0);
  std::uniform_int_distribution<int> kick(0, 128);
  std::vector<TickResult> out{sim.latest()};
  std::vector<RobotCommand> cmds;
  for (int k = 0; k < ticks; ++k) {
    if (k % 25 == 0) {  // a new command every half second, kicking now and then
      cmds.clear();
      for (RobotKey key : sim.robotKeys()) {
        cmds.push_back(test::drive(key, 0, v(rng), v(rng), 2.0 * v(rng), kick(rng)));
      }
    }
    for (RobotCommand& c : cmds) c.tick = sim.tick();
    out.push_back(sim.step(cmds));
  }
  return out;
}

void expectSameTruth(const TickResult& a, const TickResult& b) {
  ASSERT_EQ(a.tick, b.tick);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    EXPECT_EQ(a.robots[i].pose.x, b.robots[i].pose.x);
    EXPECT_EQ(a.robots[i].pose.y, b.robots[i].pose.y);
    EXPECT_EQ(a.robots[i].pose.theta, b.robots[i].pose.theta);
    EXPECT_EQ(a.robots[i].velocity, b.robots[i].velocity);
    EXPECT_EQ(a.robots[i].wheel_commanded, b.robots[i].wheel_commanded);
    EXPECT_EQ(a.robots[i].wheel_actual, b.robots[i].wheel_actual);
  }
  EXPECT_EQ(a.ball.position, b.ball.position);
  EXPECT_EQ(a.ball.velocity, b.ball.velocity);
  EXPECT_EQ(a.ball.held_by, b.ball.held_by);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    EXPECT_EQ(a.obstacles[k].position, b.obstacles[k].position);
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t e = 0; e < a.events.size(); ++e) {
    EXPECT_EQ(a.events[e].kind, b.events[e].kind);
    EXPECT_EQ(a.events[e].time, b.events[e].time);
    EXPECT_EQ(a.events[e].position, b.events[e].position);
  }
}

bool sameSensing(const RobotSensing& a, const RobotSensing& b) {
  if (a.balls.size() != b.balls.size() || a.obstacles.size() != b.obstacles.size() ||
      a.line_points.size() != b.line_points.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.balls.size(); ++i) {
    if (a.balls[i].position != b.balls[i].position || a.balls[i].confidence != b.balls[i].confidence)
      return false;
  }
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    if (a.obstacles[i].position != b.obstacles[i].position || a.obstacles[i].width != b.obstacles[i].width)
      return false;
  }
  for (std::size_t i = 0; i < a.line_points.size(); ++i) {
    if (a.line_points[i].position != b.line_points[i].position) return false;
  }
  return a.wheels.speeds == b.wheels.speeds && a.wheels.encoder_counts == b.wheels.encoder_counts;
}

TEST(Determinism, SameSeedGivesIdenticalTruthAndSensing) {
  const auto a = run(busyField(42), 250);
  const auto b = run(busyField(42), 250);
  std::size_t events = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    expectSameTruth(a[k], b[k]);
    for (std::size_t i = 0; i < a[k].sensing.size(); ++i) {
      ASSERT_TRUE(sameSensing(a[k].sensing[i], b[k].sensing[i])) << "tick " << k << " robot " << i;
    }
    events += a[k].events.size();
  }
  EXPECT_GT(events, 0u);  // the run did exercise contacts or kicks
}

TEST(Determinism, OtherSeedChangesTheNoiseNotThePhysics) {
  const auto a = run(busyField(42), 100);
  const auto b = run(busyField(43), 100);
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    expectSameTruth(a[k], b[k]);
    for (std::size_t i = 0; i < a[k].sensing.size(); ++i) {
      if (!sameSensing(a[k].sensing[i], b[k].sensing[i])) ++differing;
    }
  }
  EXPECT_EQ(differing, static_cast<int>(a.size() * a[0].sensing.size()));  // every frame
}

TEST(Determinism, RobotStreamsAreDistinct) {
  EXPECT_NE(robotStreamSeed(1, {0, 1}), robotStreamSeed(1, {0, 2}));
  EXPECT_NE(robotStreamSeed(1, {0, 1}), robotStreamSeed(1, {1, 1}));
  EXPECT_NE(robotStreamSeed(1, {0, 1}), robotStreamSeed(2, {0, 1}));
  EXPECT_EQ(robotStreamSeed(7, {1, 3}), robotStreamSeed(7, {1, 3}));
}

}  // namespace
}  // namespace omni::field_sim

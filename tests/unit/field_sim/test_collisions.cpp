// Robots against robots, obstacles and walls at full speed; obstacle tracks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "field_sim/collisions.hpp"
#include "field_sim/field_simulation.hpp"
#include "field_sim/obstacles.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

using test::quietConfig;
using test::robotAt;

constexpr double kPi = std::numbers::pi;

int countCollisions(const std::vector<FieldEvent>& events, CollisionKind kind) {
  return static_cast<int>(std::count_if(events.begin(), events.end(), [kind](const FieldEvent& e) {
    return e.kind == EventKind::kCollision && e.collision == kind;
  }));
}

TEST(RobotCollisions, HeadOnAtFullSpeedNeverPassThrough) {
  // Both drive forward at the saturated top speed (≈ 2.19 m/s along x_m) at each other.
  FieldSimConfig c = quietConfig({robotAt(0, 1, -2.0, 0.0, 0.0), robotAt(1, 1, 2.0, 0.0, kPi)});
  FieldSimulation sim(c);
  const double diameter = 2.0 * c.body.radius;
  double closest = 1e9;
  int collisions = 0;
  double top_speed = 0.0;
  for (int k = 0; k < 150; ++k) {
    const TickResult& r = sim.step({test::drive({0, 1}, sim.tick(), 4.0, 0.0, 0.0),
                                    test::drive({1, 1}, sim.tick(), 4.0, 0.0, 0.0)});
    const Vec2 a = r.robots[0].pose.position();
    const Vec2 b = r.robots[1].pose.position();
    closest = std::min(closest, (a - b).norm());
    ASSERT_LT(a.x(), b.x()) << "tick " << k;  // never through each other
    collisions += countCollisions(r.events, CollisionKind::kRobotRobot);
    top_speed = std::max(top_speed, r.robots[0].velocity.x());
  }
  EXPECT_GT(top_speed, 2.0);
  EXPECT_GT(closest, diameter - 1e-3);
  EXPECT_EQ(collisions, 1);  // one contact onset, however long they push
}

TEST(RobotCollisions, FullSpeedIntoAStaticObstacle) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, -3.0, 0.0, 0.0)});
  ObstacleConfig o;
  o.radius = 0.3;
  o.position = {0.0, 0.0};
  c.obstacles.push_back(o);
  FieldSimulation sim(c);
  double closest = 1e9;
  int collisions = 0;
  for (int k = 0; k < 150; ++k) {
    const TickResult& r = sim.step({test::drive({0, 1}, sim.tick(), 4.0, 0.0, 0.0)});
    const Vec2 p = r.robots[0].pose.position();
    closest = std::min(closest, (p - o.position).norm());
    ASSERT_LT(p.x(), o.position.x()) << "tick " << k;
    collisions += countCollisions(r.events, CollisionKind::kRobotObstacle);
  }
  EXPECT_GT(closest, c.body.radius + o.radius - 1e-3);
  EXPECT_EQ(collisions, 1);
}

TEST(RobotCollisions, WallsKeepRobotsOnTheFieldAndObstaclesPushThem) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 6.0, -4.0, 0.0)});
  FieldSimulation sim(c);
  int walls = 0;
  for (int k = 0; k < 300; ++k) {  // 6 s straight at the side wall (x = 10), beside the goal
    const TickResult& r = sim.step({test::drive({0, 1}, sim.tick(), 4.0, 0.0, 0.0)});
    ASSERT_LE(r.robots[0].pose.x, 10.0 - c.body.radius + 1e-9);
    walls += countCollisions(r.events, CollisionKind::kRobotWall);
  }
  EXPECT_NEAR(sim.latest().robots[0].pose.x, 10.0 - c.body.radius, 1e-3);
  EXPECT_EQ(walls, 1);
}

TEST(RobotCollisions, LabWallsKeepRobotsInTheLab) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, kPi / 2)});
  c.field = FieldGeometry::lab();
  c.ball.initial_position = {-2.0, -1.5};
  FieldSimulation sim(c);
  const TickResult& r = test::runConstant(sim, {{0, 1}}, 4.0, 0.0, 0.0, 150);
  const double wall = 0.5 * 4.2 + c.field.wall_margin;  // 2.5 m
  EXPECT_NEAR(r.robots[0].pose.y, wall - c.body.radius, 1e-3);
}

TEST(RobotCollisions, MovingObstacleShovesAParkedRobot) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
  ObstacleConfig o;
  o.radius = 0.25;
  o.motion = ObstacleMotion::kLinear;
  o.position = {-2.0, 0.0};
  o.end = {2.0, 0.0};
  o.speed = 1.0;
  c.obstacles.push_back(o);
  FieldSimulation sim(c);
  for (int k = 0; k < 150; ++k) {
    const TickResult& r = sim.step({});
    const double gap = (r.robots[0].pose.position() - r.obstacles[0].position).norm();
    ASSERT_GT(gap, 2 * 0.25 - 1e-3) << "tick " << k;
  }
  EXPECT_GT(sim.latest().robots[0].pose.x, 1.0);  // shoved along the track
}

TEST(Obstacles, LinearTrackGoesBackAndForth) {
  ObstacleConfig o;
  o.motion = ObstacleMotion::kLinear;
  o.position = {0.0, 0.0};
  o.end = {2.0, 0.0};
  o.speed = 0.5;
  const MovingObstacle m(o);
  EXPECT_NEAR((m.position(0.0) - Vec2(0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.position(2.0) - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.position(4.0) - Vec2(2.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.position(6.0) - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.position(8.0) - Vec2(0.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.velocity(1.0).x(), 0.5, 1e-12);
  EXPECT_NEAR(m.velocity(5.0).x(), -0.5, 1e-12);
  // Velocity is the derivative of position.
  const double h = 1e-6;
  EXPECT_NEAR((m.position(5.0 + h).x() - m.position(5.0 - h).x()) / (2 * h), m.velocity(5.0).x(), 1e-6);
}

TEST(Obstacles, CircularTrackKeepsItsRadiusAndSpeed) {
  ObstacleConfig o;
  o.motion = ObstacleMotion::kCircular;
  o.position = {1.0, -1.0};
  o.track_radius = 1.5;
  o.angular_speed = -0.8;
  o.phase = 0.3;
  const MovingObstacle m(o);
  for (double t : {0.0, 0.7, 3.1, 10.0}) {
    EXPECT_NEAR((m.position(t) - o.position).norm(), 1.5, 1e-12);
    EXPECT_NEAR(m.velocity(t).norm(), 1.5 * 0.8, 1e-12);
    const double h = 1e-6;
    EXPECT_NEAR(((m.position(t + h) - m.position(t - h)) / (2 * h) - m.velocity(t)).norm(), 0.0, 1e-6);
  }
  EXPECT_NEAR((m.position(0.0) - (o.position + 1.5 * Vec2(std::cos(0.3), std::sin(0.3)))).norm(), 0.0,
              1e-12);
}

TEST(ContactGeometry, CircleAgainstSegmentAndCircle) {
  const Segment s{{0.0, 0.0}, {2.0, 0.0}};
  const Contact c = circleSegmentContact({1.0, 0.1}, 0.25, s);
  ASSERT_TRUE(c.touching);
  EXPECT_NEAR(c.depth, 0.15, 1e-12);
  EXPECT_NEAR(c.normal.y(), 1.0, 1e-12);
  // Beyond the end the nearest point is the end point.
  const Contact e = circleSegmentContact({2.1, 0.1}, 0.25, s);
  ASSERT_TRUE(e.touching);
  EXPECT_NEAR(e.depth, 0.25 - std::sqrt(0.02), 1e-12);
  EXPECT_FALSE(circleSegmentContact({1.0, 0.3}, 0.25, s).touching);
  const Contact cc = circleCircleContact({0.4, 0.0}, 0.25, {0.0, 0.0}, 0.25);
  ASSERT_TRUE(cc.touching);
  EXPECT_NEAR(cc.depth, 0.1, 1e-12);
  EXPECT_NEAR(cc.normal.x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace omni::field_sim

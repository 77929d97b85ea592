// sim/control applied to FieldSimulation: ball and robot placements take effect at the next
// step; bad samples are dropped, counted and change nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "field_sim/sim_control.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

msg::SimControl ball(double x, double y, double vx = 0.0, double vy = 0.0) {
  msg::SimControl c;
  c.seq(1);
  c.kind(msg::SIM_CONTROL_PLACE_BALL);
  c.position().x(x);
  c.position().y(y);
  c.velocity().x(vx);
  c.velocity().y(vy);
  return c;
}

msg::SimControl robot(std::uint8_t team, std::uint8_t id, double x, double y, double theta) {
  msg::SimControl c;
  c.seq(2);
  c.kind(msg::SIM_CONTROL_PLACE_ROBOT);
  c.team(team);
  c.robot(id);
  c.pose().x(x);
  c.pose().y(y);
  c.pose().theta(theta);
  return c;
}

FieldSimulation makeSim() {
  return FieldSimulation(test::quietConfig({test::robotAt(0, 1, -3.0, 0.0, 0.0), test::robotAt(1, 2, 3.0, 1.0, 0.0)}));
}

TEST(SimControl, PlacesTheBallAtTheNextStep) {
  FieldSimulation sim = makeSim();
  SimControlCounters n;
  EXPECT_FALSE(applySimControl(sim, ball(0.0, 0.0), n));
  const TickResult& r = sim.step({});
  EXPECT_NEAR(r.ball.position.x(), 0.0, 1e-9);
  EXPECT_NEAR(r.ball.position.y(), 0.0, 1e-9);
  EXPECT_EQ(n.balls, 1u);
  EXPECT_EQ(n.invalid, 0u);
}

TEST(SimControl, PlacedBallKeepsItsVelocity) {
  FieldSimulation sim = makeSim();
  SimControlCounters n;
  EXPECT_FALSE(applySimControl(sim, ball(1.0, -2.0, 1.0, 0.0), n));
  const TickResult& r = sim.step({});
  EXPECT_GT(r.ball.position.x(), 1.0);
  EXPECT_GT(r.ball.velocity.x(), 0.9);
}

TEST(SimControl, PlacesARobotAtRest) {
  FieldSimulation sim = makeSim();
  SimControlCounters n;
  EXPECT_FALSE(applySimControl(sim, robot(1, 2, 2.0, -1.0, 1.0), n));
  const TickResult& r = sim.step({});
  EXPECT_NEAR(r.robots[1].pose.x, 2.0, 1e-6);
  EXPECT_NEAR(r.robots[1].pose.y, -1.0, 1e-6);
  EXPECT_NEAR(r.robots[1].pose.theta, 1.0, 1e-6);
  EXPECT_EQ(n.robots, 1u);
}

TEST(SimControl, BadSamplesAreDroppedAndCountedWithoutChange) {
  FieldSimulation sim = makeSim();
  SimControlCounters n;
  msg::SimControl unknown_kind = ball(0.0, 0.0);
  unknown_kind.kind(static_cast<msg::SimControlKind>(7));
  const msg::SimControl bad[] = {
      ball(kNan, 0.0),   ball(0.0, kInf),       ball(0.0, 0.0, kNan, 0.0), ball(0.0, 0.0, 30.0, 0.0),
      ball(20.0, 0.0),   ball(0.0, -7.5),       robot(0, 5, 0.0, 0.0, 0.0), robot(2, 1, 0.0, 0.0, 0.0),
      robot(0, 1, kNan, 0.0, 0.0), robot(0, 1, 0.0, 0.0, kInf), robot(0, 1, 0.0, 9.0, 0.0), unknown_kind,
  };
  for (const msg::SimControl& c : bad) EXPECT_TRUE(applySimControl(sim, c, n));
  EXPECT_EQ(n.invalid, std::size(bad));
  EXPECT_EQ(n.balls + n.robots, 0u);
  const TickResult& r = sim.step({});
  EXPECT_NEAR(r.ball.position.x(), -8.5, 1e-9);
  EXPECT_NEAR(r.ball.position.y(), 5.5, 1e-9);
  EXPECT_NEAR(r.robots[0].pose.x, -3.0, 1e-6);
  EXPECT_NEAR(r.robots[0].pose.y, 0.0, 1e-6);
}

}  // namespace
}  // namespace omni::field_sim

// Configuration: presets, names, and validation that names the offending field.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "field_sim/field_config.hpp"
#include "field_sim/field_layout.hpp"
#include "field_sim/field_simulation.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

// Expects validate() to throw std::invalid_argument mentioning `field`.
void expectRejected(const std::function<void(FieldSimConfig&)>& spoil, const std::string& field) {
  FieldSimConfig c = test::quietConfig({test::robotAt(0, 1, 0.0, 0.0, 0.0)});
  spoil(c);
  try {
    validate(c);
    ADD_FAILURE() << "accepted a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(FieldConfig, DefaultsAndPresetsAreValid) {
  EXPECT_NO_THROW(validate(FieldSimConfig{}));
  FieldSimConfig lab;
  lab.field = FieldGeometry::preset("lab");
  lab.ball.initial_position = {0.0, 0.0};
  EXPECT_NO_THROW(validate(lab));
  EXPECT_DOUBLE_EQ(FieldGeometry::preset("msl").length, 18.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::preset("msl").width, 12.0);
  EXPECT_DOUBLE_EQ(FieldGeometry::preset("lab").length, 5.1);
  EXPECT_DOUBLE_EQ(FieldGeometry::preset("lab").width, 4.2);
  EXPECT_THROW(FieldGeometry::preset("spl"), std::invalid_argument);
  EXPECT_EQ(plantKindFromName("dynamic"), PlantKind::kDynamic);
  EXPECT_EQ(plantKindFromName("identified"), PlantKind::kIdentified);
  EXPECT_THROW(plantKindFromName("kinematic"), std::invalid_argument);
  EXPECT_EQ(FieldSimConfig{}.plant.kind, PlantKind::kDynamic);
}

TEST(FieldConfig, ValidationNamesTheField) {
  expectRejected([](FieldSimConfig& c) { c.tick_s = 0.0; }, "tick_s");
  expectRejected([](FieldSimConfig& c) { c.tick_s = std::nan(""); }, "tick_s");
  expectRejected([](FieldSimConfig& c) { c.field.length = 0.5; }, "field.length");
  expectRejected([](FieldSimConfig& c) { c.field.goal_depth = 2.0; }, "field.goal_depth");
  expectRejected([](FieldSimConfig& c) { c.plant.substeps_per_tick = 2; }, "plant.substeps_per_tick");
  expectRejected([](FieldSimConfig& c) { c.plant.gains = MotorGains{1.0, 1.0, 0.0}; },
                 "plant.gains.setpoint_weight");
  expectRejected([](FieldSimConfig& c) { c.ball.rolling_deceleration = -0.1; },
                 "ball.rolling_deceleration");
  expectRejected([](FieldSimConfig& c) { c.ball.initial_position = {50.0, 0.0}; },
                 "ball.initial_position");
  expectRejected([](FieldSimConfig& c) { c.body.capture_half_angle = 1.0; }, "body.capture_half_angle");
  expectRejected([](FieldSimConfig& c) { c.sensors.ball.miss_probability = 1.0; },
                 "sensors.ball.miss_probability");
  expectRejected([](FieldSimConfig& c) { c.sensors.vision_range = -1.0; }, "sensors.vision_range");
  expectRejected([](FieldSimConfig& c) { c.robots[0].key.team = 2; }, "robots[0].key.team");
  expectRejected([](FieldSimConfig& c) { c.robots[0].key.id = 0; }, "robots[0].key.id");
  expectRejected([](FieldSimConfig& c) { c.robots.push_back(c.robots[0]); }, "robots[1].key");
  expectRejected([](FieldSimConfig& c) { c.robots[0].initial_pose.x = 30.0; },
                 "robots[0].initial_pose");
  expectRejected([](FieldSimConfig& c) {
    c.obstacles.emplace_back();
    c.obstacles[0].radius = 0.0;
  }, "obstacles[0].radius");
  expectRejected([](FieldSimConfig& c) { c.limits.max_speed = 0.0; }, "limits.max_speed");
  // The simulation validates too.
  FieldSimConfig bad;
  bad.tick_s = -1.0;
  EXPECT_THROW(FieldSimulation{bad}, std::invalid_argument);
}

TEST(FieldLayout, WallsGoalsAndLinesOfTheMslField) {
  const FieldLayout layout(FieldGeometry::msl());
  // 4 border walls + 3 segments per goal.
  EXPECT_EQ(layout.solids().size(), 10u);
  EXPECT_EQ(layout.lineCircles().size(), 1u);
  EXPECT_EQ(layout.goalSide({9.2, 0.5}, 0.11), 1);
  EXPECT_EQ(layout.goalSide({-9.2, -0.5}, 0.11), -1);
  EXPECT_EQ(layout.goalSide({9.05, 0.5}, 0.11), 0);  // on the line, not wholly over it
  EXPECT_EQ(layout.goalSide({9.2, 1.2}, 0.11), 0);   // beside the post
  EXPECT_TRUE(layout.whollyOut({9.2, 1.2}, 0.11));
  EXPECT_FALSE(layout.whollyOut({3.0, 6.05}, 0.11));
  EXPECT_TRUE(layout.whollyOut({3.0, 6.2}, 0.11));
  // A ray from the centre spot along +x crosses the centre circle at 2 m, the penalty and goal
  // area lines at 6.75 and 8.25 m and the goal line at 9 m.
  const auto hits = layout.lineCrossings({0.0, 0.0}, {1.0, 0.0}, 0.1, 20.0);
  ASSERT_EQ(hits.size(), 4u);
  EXPECT_NEAR(hits[0], 2.0, 1e-12);
  EXPECT_NEAR(hits[1], 6.75, 1e-12);
  EXPECT_NEAR(hits[2], 8.25, 1e-12);
  EXPECT_NEAR(hits[3], 9.0, 1e-12);
}

}  // namespace
}  // namespace omni::field_sim

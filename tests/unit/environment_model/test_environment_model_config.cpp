// environment_model's configuration section: the example config, the start pose override the
// simulation launcher uses, and the mapping onto the model's parameters.

#include <gtest/gtest.h>

#include <string>

#include "environment_model/environment_model_config.hpp"
#include "frame/cli.hpp"

namespace omni::environment_model {
namespace {

frame::ServiceSpec spec() {
  frame::ServiceSpec s("environment_model", "test");
  s.declare_config = declareConfig;
  return s;
}

EnvironmentModelParams read(const frame::Config& c) {
  return paramsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
}

const std::string kRobotYaml = std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml";

TEST(EnvironmentModelConfig, TheExampleConfigIsAcceptedAndReadAsDocumented) {
  const frame::Config c = frame::serviceSchema(spec()).load(kRobotYaml);
  const EnvironmentModelParams p = read(c);
  EXPECT_EQ(p.robot, 2);
  EXPECT_EQ(p.ball.tracker.kind, core::FilterKind::kHInfinity);
  EXPECT_DOUBLE_EQ(p.ball.tracker.kalman_x.measurement_variance, 0.05 * 0.05);
  EXPECT_DOUBLE_EQ(p.ball.timeout_s, 1.0);
  EXPECT_EQ(p.max_obstacles, 10U);
  EXPECT_EQ(p.start_pose.x, 0.0);
  EXPECT_EQ(p.start_pose.theta, 0.0);
}

TEST(EnvironmentModelConfig, DefaultsAndTheLaunchersStartPose) {
  const frame::ConfigSchema schema = frame::serviceSchema(spec());
  const frame::Config c = schema.defaults({{"robot", "3"},
                                           {"environment_model.start_pose", "[-1.5, 2, 3.14]"},
                                           {"environment_model.ball_filter", "kalman"}});
  const EnvironmentModelParams p = read(c);
  EXPECT_DOUBLE_EQ(p.start_pose.x, -1.5);
  EXPECT_DOUBLE_EQ(p.start_pose.y, 2.0);
  EXPECT_DOUBLE_EQ(p.start_pose.theta, 3.14);
  EXPECT_EQ(p.ball.tracker.kind, core::FilterKind::kKalman);
  // Without measurement_noise the Kalman filter keeps the thesis' values.
  EXPECT_DOUBLE_EQ(p.ball.tracker.kalman_x.measurement_variance,
                   core::KalmanAxisParams::thesisX().measurement_variance);
  EXPECT_DOUBLE_EQ(p.ball.timeout_s, 1.0);
  EXPECT_DOUBLE_EQ(p.ball.gate_m, 1.0);
  EXPECT_DOUBLE_EQ(p.odometry_noise.translation, 1e-3);
  EXPECT_DOUBLE_EQ(p.ball.bounds.x(), 10.0);  // MSL: 18 x 12 m, walls 1 m out
  EXPECT_DOUBLE_EQ(p.ball.bounds.y(), 7.0);
  EXPECT_DOUBLE_EQ(p.ball.max_speed, 12.0);
  const EnvironmentModelParams small = read(schema.defaults(
      {{"robot", "3"}, {"environment_model.field_bounds", "[6.4, 4.4]"},
       {"environment_model.ball_max_speed", "8"}}));
  EXPECT_DOUBLE_EQ(small.ball.bounds.x(), 6.4);
  EXPECT_DOUBLE_EQ(small.ball.bounds.y(), 4.4);
  EXPECT_DOUBLE_EQ(small.ball.max_speed, 8.0);
  frame::HealthStats health("environment_model");
  EXPECT_NO_THROW(EnvironmentModel(p, health));
}

TEST(EnvironmentModelConfig, BadValuesAreConfigErrors) {
  const frame::ConfigSchema schema = frame::serviceSchema(spec());
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"environment_model.start_pose", "[1, 2]"},
           {"environment_model.ball_filter", "particle"},
           {"environment_model.ball_timeout", "0"},
           {"environment_model.odometry_noise", "[0.1, -1, 0]"},
           {"environment_model.max_obstacles", "100"},
           {"environment_model.field_bounds", "[10]"},
           {"environment_model.field_bounds", "[0, 7]"},
           {"environment_model.ball_max_speed", "0"}}) {
    EXPECT_THROW(schema.defaults({{"robot", "1"}, {key, value}}), frame::ConfigError) << key;
  }
}

}  // namespace
}  // namespace omni::environment_model

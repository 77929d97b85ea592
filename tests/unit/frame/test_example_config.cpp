// deploy/config/robot.yaml validates against the keys it documents, read the way each process
// reads it: the shared keys, the process's own section, the other sections skipped.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "frame/cli.hpp"
#include "frame_test_support.hpp"

namespace omni::frame {
namespace {

const std::string kRobotYaml = std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml";

// The sections as robot.yaml documents them, declared the way the services will.
ServiceSpec tacticsSpec() {
  ServiceSpec spec("tactics", "behaviours, path planning and motion control");
  spec.declare_config = [](ConfigSchema& s) {
    s.choice("tactics.controller", {"op", "vv"},
             "path following: orthogonal projection or virtual vehicle")
        .defaults("op");
    s.choice("tactics.method", {"nonlinear", "nmpc"}, "motion controller").defaults("nonlinear");
    s.number("tactics.desired_speed", "v_d [m/s]").range(0, 2.2).defaults(1.0);
    s.number("tactics.path_gain", "k of (4.11) [1/m]").atLeast(0).defaults(2.5);
    s.numbers("tactics.rotation_gains", "rotation PD k1, k2")
        .length(2)
        .atLeast(0)
        .defaults(std::vector<double>{4.15, 3.0});
    s.flag("tactics.dribbling", "whether to dribble").defaults(true);
    s.integer("tactics.nmpc.horizon_steps", "prediction steps").range(1, 20).defaults(3);
    s.number("tactics.nmpc.step", "tau [s]").range(0.01, 1).defaults(0.2);
  };
  return spec;
}

ServiceSpec robotServerSpec() {
  ServiceSpec spec("robot_server", "the TMC200 hardware service");
  spec.declare_config = [](ConfigSchema& s) {
    s.text("robot_server.device", "serial port").defaults("/dev/ttyUSB0");
    s.integer("robot_server.baud", "baud rate").atLeast(1200).defaults(57600);
    s.number("robot_server.wheel_distance", "L_w [m]").range(0.1, 0.5).defaults(0.195);
    s.number("robot_server.max_wheel_speed", "[m/s]").range(0.1, 5).defaults(1.9);
    s.number("robot_server.watchdog_timeout", "[s]").range(0.02, 2).defaults(0.1);
  };
  return spec;
}

ServiceSpec environmentModelSpec() {
  ServiceSpec spec("environment_model", "localization and tracking");
  spec.declare_config = [](ConfigSchema& s) {
    s.choice("environment_model.ball_filter", {"hinf", "kalman"}, "ball estimator")
        .defaults("hinf");
    s.numbers("environment_model.measurement_noise", "ball position sigma x, y [m]")
        .length(2)
        .atLeast(0);
    s.number("environment_model.ball_timeout", "[s]").range(0, 10).defaults(0.5);
    s.integer("environment_model.max_obstacles", "tracked at once").range(0, 64).defaults(10);
  };
  return spec;
}

TEST(ExampleConfig, EveryProcessAcceptsItsSectionAndTheSharedKeys) {
  for (const ServiceSpec& spec : {tacticsSpec(), robotServerSpec(), environmentModelSpec()}) {
    const Config c = serviceSchema(spec).load(kRobotYaml);
    const FrameSettings frame = readFrameSettings(c, ServiceScope::Robot);
    EXPECT_EQ(frame.team_slot, 0) << spec.name;
    EXPECT_EQ(frame.team_name, "attempto") << spec.name;
    EXPECT_EQ(frame.robot, 2) << spec.name;
    EXPECT_EQ(frame.time_mode, TimeMode::Realtime) << spec.name;
  }
}

TEST(ExampleConfig, ValuesReadAsDocumented) {
  const Config t = serviceSchema(tacticsSpec()).load(kRobotYaml);
  EXPECT_EQ(t.get<std::string>("tactics.controller"), "op");
  EXPECT_EQ(t.get<std::vector<double>>("tactics.rotation_gains"), (std::vector<double>{4.15, 3.0}));
  EXPECT_EQ(t.get<int>("tactics.nmpc.horizon_steps"), 3);
  const Config r = serviceSchema(robotServerSpec()).load(kRobotYaml);
  EXPECT_EQ(r.get<int>("robot_server.baud"), 57600);
  EXPECT_DOUBLE_EQ(r.get<double>("robot_server.wheel_distance"), 0.195);
  const Config e = serviceSchema(environmentModelSpec()).load(kRobotYaml);
  EXPECT_EQ(e.get<std::vector<double>>("environment_model.measurement_noise"),
            (std::vector<double>{0.05, 0.05}));
}

TEST(ExampleConfig, TheErrorQuotedInItsHeaderIsTheOneAProcessGives) {
  std::ifstream in(kRobotYaml);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string good = "  controller: op ";
  const auto at = yaml.find(good);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, good.size(), "  controller: xx ");
  try {
    serviceSchema(tacticsSpec()).parse(yaml, "deploy/config/robot.yaml");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string line = std::string("tactics: config error: ") + e.what();
    EXPECT_NE(yaml.find("#   " + line + "\n"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace omni::frame

// deploy/config/robot.yaml is read by every process of a robot exactly as the process reads it:
// each one's real key declarations (declareConfig / declare*Keys of the service), the shared
// keys, its own section, the other sections skipped. A key added to a service and to the file
// is checked here at once; a key in the file that its service does not know fails here.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "comm_server/comm_server_settings.hpp"
#include "environment_model/environment_model_config.hpp"
#include "frame/cli.hpp"
#include "image_processor/image_processor_config.hpp"
#include "image_server/image_server_config.hpp"
#include "robot_server/robot_server_settings.hpp"
#include "tactics/tactics_config.hpp"

namespace omni::frame {
namespace {

const std::string kRobotYaml = std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml";

ServiceSpec spec(const char* name, std::function<void(ConfigSchema&)> declare) {
  ServiceSpec s(name, "robot process");
  s.declare_config = std::move(declare);
  return s;
}

std::vector<ServiceSpec> robotProcesses() {
  return {spec("tactics", tactics::declareConfig),
          spec("robot_server", robot_server::declareRobotServerKeys),
          spec("comm_server", comm_server::declareCommServerKeys),
          spec("environment_model", environment_model::declareConfig),
          spec("image_server", image_server::declareConfig),
          spec("image_processor", image_processor::declareConfig)};
}

TEST(RobotYaml, EveryProcessAcceptsItsSectionAndTheSharedKeys) {
  for (const ServiceSpec& s : robotProcesses()) {
    try {
      const Config c = serviceSchema(s).load(kRobotYaml);
      const FrameSettings frame = readFrameSettings(c, ServiceScope::Robot);
      EXPECT_EQ(frame.team_slot, 0) << s.name;
      EXPECT_EQ(frame.team_name, "attempto") << s.name;
      EXPECT_EQ(frame.robot, 2) << s.name;
      EXPECT_EQ(frame.time_mode, TimeMode::Realtime) << s.name;
    } catch (const ConfigError& e) {
      ADD_FAILURE() << s.name << ": " << e.what();
    }
  }
}

TEST(RobotYaml, ValuesReadAsTheFileSays) {
  const Config t = serviceSchema(robotProcesses()[0]).load(kRobotYaml);
  EXPECT_EQ(t.get<std::string>("tactics.controller"), "op");
  EXPECT_DOUBLE_EQ(t.get<double>("tactics.path_gain"), 2.5);
  const Config r = serviceSchema(robotProcesses()[1]).load(kRobotYaml);
  EXPECT_EQ(r.get<int>("robot_server.baud"), 57600);
  EXPECT_DOUBLE_EQ(r.get<double>("robot_server.wheel_distance"), 0.195);
  const Config e = serviceSchema(robotProcesses()[3]).load(kRobotYaml);
  EXPECT_EQ(e.get<std::vector<double>>("environment_model.measurement_noise"),
            (std::vector<double>{0.05, 0.05}));
}

TEST(RobotYaml, AnUnknownKeyInASectionIsRefusedByItsProcess) {
  std::ifstream in(kRobotYaml);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string section = "\ncomm_server:\n";
  const auto at = yaml.find(section);
  ASSERT_NE(at, std::string::npos);
  yaml.insert(at + section.size(), "  rate_hzz: 5\n");
  EXPECT_THROW(serviceSchema(robotProcesses()[2]).parse(yaml, "robot.yaml"), ConfigError);
  // The other processes skip the comm_server section.
  EXPECT_NO_THROW(serviceSchema(robotProcesses()[0]).parse(yaml, "robot.yaml"));
}

TEST(RobotYaml, TheErrorQuotedInItsHeaderIsTheOneAProcessGives) {
  std::ifstream in(kRobotYaml);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string good = "  controller: op ";
  const auto at = yaml.find(good);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, good.size(), "  controller: xx ");
  try {
    serviceSchema(robotProcesses()[0]).parse(yaml, "deploy/config/robot.yaml");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string line = std::string("tactics: config error: ") + e.what();
    EXPECT_NE(yaml.find("#   " + line + "\n"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace omni::frame

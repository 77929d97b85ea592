#include "frame/frame_keys.hpp"

namespace omni::frame {

const std::vector<std::string>& serviceSections() {
  static const std::vector<std::string> names = {
      "image_server", "image_processor", "environment_model", "tactics",
      "robot_server", "comm_server",     "referee_bridge",    "field_sim",
      "arbiter"};
  return names;
}

void declareFrameKeys(ConfigSchema& schema, ServiceScope scope) {
  schema.integer("team.slot", "the team's slot in the match (0 or 1); selects the team DDS domain")
      .range(0, 1)
      .defaults(0);
  schema.text("team.name", "the team's name, shown in logs").defaults("omniteam");
  KeySpec& robot =
      schema
          .integer("robot", "the robot's number in its team (the shirt number); --robot N sets it")
          .range(1, 8);
  if (scope == ServiceScope::Robot) {
    robot.required();
  } else {
    robot.optional();
  }
  schema
      .choice(
          "time.mode", {"realtime", "lockstep"},
          "realtime: camera-paced 20 ms cycles; lockstep: time from received messages (simulation)")
      .defaults("realtime");
}

FrameSettings readFrameSettings(const Config& config, ServiceScope scope) {
  FrameSettings s;
  s.scope = scope;
  s.team_slot = config.get<int>("team.slot");
  s.team_name = config.get<std::string>("team.name");
  s.robot = scope == ServiceScope::Robot ? config.get<int>("robot") : 0;
  s.time_mode = parseTimeMode(config.get<std::string>("time.mode"));
  return s;
}

}  // namespace omni::frame

#include "robot_server/robot_server_settings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace omni::robot_server {
namespace {

constexpr std::array<int, 6> kBauds{9600, 19200, 38400, 57600, 115200, 230400};

}  // namespace

void declareRobotServerKeys(frame::ConfigSchema& s) {
  s.text("robot_server.device", "serial port of the TMC200 board (--port overrides it)")
      .defaults("/dev/ttyUSB0");
  s.integer("robot_server.baud", "serial baud rate: 9600|19200|38400|57600|115200|230400")
      .range(9600, 230400)
      .defaults(57600);
  s.number("robot_server.wheel_distance", "L_w [m] of the real base (--sim: from sim/boards)")
      .range(0.1, 0.5)
      .defaults(0.195);
  s.number("robot_server.max_wheel_speed", "wheel speed limit of the allocation [m/s]")
      .range(0.1, 1.9)
      .defaults(1.9);
  s.choice("robot_server.priority", {"translation", "rotation"},
           "motion kept when the wheels saturate (thesis ch. 3.5.2)")
      .defaults("translation");
  s.integer("robot_server.command_timeout_ms",
            "no valid drive command for this long [ms]: the wheels get 0")
      .range(20, 2000)
      .defaults(100);
  s.integer("robot_server.answer_wait_ms",
            "lockstep: wall-clock bound [ms] on the wait for the board's answer to a cycle")
      .range(0, 1000)
      .defaults(50);
  s.integer("robot_server.idle_answer_grace_ms",
            "lockstep: wall-clock wait [ms] of a tick without a fresh command before the robot "
            "server answers it with zero wheels (0: at once)")
      .range(0, 1000)
      .defaults(10);
  s.number("robot_server.sim_board_timeout_s", "--sim: how long to wait for sim/boards [s]")
      .range(0.1, 600)
      .defaults(60.0);
}

RobotServerSettings readRobotServerSettings(const frame::Config& config) {
  const frame::ConfigSection c = config.section("robot_server");
  RobotServerSettings s;
  s.device = c.get<std::string>("device");
  s.baud = c.get<int>("baud");
  if (std::find(kBauds.begin(), kBauds.end(), s.baud) == kBauds.end()) {
    throw frame::ConfigError(config.origin("robot_server.baud"), std::nullopt, "robot_server.baud",
                             "expected one of 9600|19200|38400|57600|115200|230400, got " +
                                 std::to_string(s.baud));
  }
  s.wheel_distance = c.get<double>("wheel_distance");
  s.max_wheel_speed = c.get<double>("max_wheel_speed");
  s.priority = c.get<std::string>("priority") == "rotation" ? core::MotionPriority::kRotation
                                                            : core::MotionPriority::kTranslation;
  s.command_timeout = std::chrono::milliseconds(c.get<int>("command_timeout_ms"));
  s.answer_wait = std::chrono::milliseconds(c.get<int>("answer_wait_ms"));
  s.idle_answer_grace = std::chrono::milliseconds(c.get<int>("idle_answer_grace_ms"));
  s.sim_board_timeout = std::chrono::milliseconds(
      static_cast<std::int64_t>(std::llround(c.get<double>("sim_board_timeout_s") * 1000.0)));
  return s;
}

core::RobotGeometry configuredGeometry(const RobotServerSettings& settings) {
  return core::RobotGeometry(settings.wheel_distance, std::numbers::pi / 6.0,
                             settings.max_wheel_speed);
}

core::RobotGeometry simulatedGeometry(bool goalkeeper, const RobotServerSettings& settings) {
  const core::RobotGeometry base =
      goalkeeper ? core::RobotGeometry::goalkeeper() : core::RobotGeometry::fieldPlayer();
  return core::RobotGeometry(base.wheel_distance, base.wheel_angle,
                             std::min(base.max_wheel_speed, settings.max_wheel_speed));
}

RobotServerConfig makeRobotServerConfig(const RobotServerSettings& settings,
                                        const frame::FrameSettings& frame,
                                        const core::RobotGeometry& geometry) {
  RobotServerConfig c;
  c.robot = frame.robot;
  c.geometry = geometry;
  c.priority = settings.priority;
  c.command_timeout_ns = std::chrono::nanoseconds(settings.command_timeout).count();
  c.lockstep = frame.time_mode == frame::TimeMode::Lockstep;
  c.idle_answer_grace_ns = std::chrono::nanoseconds(settings.idle_answer_grace).count();
  return c;
}

std::optional<SimBoardChoice> findSimBoard(const std::vector<msg::SimBoard>& boards, int team,
                                           int robot) {
  std::optional<SimBoardChoice> found;
  for (const msg::SimBoard& b : boards) {
    if (b.team() != team || b.robot() != robot || b.port().empty()) continue;
    found = SimBoardChoice{b.port(), b.goalkeeper()};  // the latest entry wins
  }
  return found;
}

}  // namespace omni::robot_server

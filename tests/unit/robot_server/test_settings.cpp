// The robot server's configuration: the example file, defaults, errors, and the choice of the
// emulated board on sim/boards.

#include <gtest/gtest.h>

#include <string>

#include "frame/cli.hpp"
#include "robot_server/robot_server_settings.hpp"

namespace omni::robot_server {
namespace {

frame::ServiceSpec spec() {
  frame::ServiceSpec s("robot_server", "the TMC200 hardware service");
  s.declare_config = declareRobotServerKeys;
  return s;
}

TEST(RobotServerSettings, TheExampleConfigLoads) {
  const frame::Config c =
      frame::serviceSchema(spec()).load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml");
  const RobotServerSettings s = readRobotServerSettings(c);
  EXPECT_EQ(s.device, "/dev/ttyUSB0");
  EXPECT_EQ(s.baud, 57600);
  EXPECT_DOUBLE_EQ(s.wheel_distance, 0.195);
  EXPECT_EQ(s.priority, core::MotionPriority::kTranslation);
  EXPECT_EQ(s.command_timeout, std::chrono::milliseconds(100));
  EXPECT_EQ(s.answer_wait, std::chrono::milliseconds(50));
  EXPECT_EQ(s.sim_board_timeout, std::chrono::milliseconds(60000));
}

TEST(RobotServerSettings, OverridesAndTheirChecks) {
  const frame::ConfigSchema schema = frame::serviceSchema(spec());
  const frame::Config c = schema.defaults({{"robot", "3"},
                                           {"robot_server.priority", "rotation"},
                                           {"robot_server.command_timeout_ms", "200"},
                                           {"time.mode", "lockstep"}});
  const RobotServerSettings s = readRobotServerSettings(c);
  EXPECT_EQ(s.priority, core::MotionPriority::kRotation);
  const frame::FrameSettings frame = frame::readFrameSettings(c, frame::ServiceScope::Robot);
  const RobotServerConfig rc = makeRobotServerConfig(s, frame, configuredGeometry(s));
  EXPECT_EQ(rc.robot, 3);
  EXPECT_TRUE(rc.lockstep);
  EXPECT_EQ(rc.command_timeout_ns, 200'000'000);
  EXPECT_EQ(rc.priority, core::MotionPriority::kRotation);

  EXPECT_THROW(schema.defaults({{"robot", "1"}, {"robot_server.priority", "both"}}), frame::ConfigError);
  EXPECT_THROW(schema.defaults({{"robot", "1"}, {"robot_server.max_wheel_speed", "2.5"}}),
               frame::ConfigError);
  const frame::Config odd_baud = schema.defaults({{"robot", "1"}, {"robot_server.baud", "50000"}});
  try {
    readRobotServerSettings(odd_baud);
    FAIL() << "no ConfigError";
  } catch (const frame::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--set: robot_server.baud: expected one of 9600|19200|38400|57600|115200|230400, got 50000");
  }
}

TEST(RobotServerSettings, SimulatedBaseFollowsTheGoalkeeperFlag) {
  RobotServerSettings s;
  EXPECT_DOUBLE_EQ(simulatedGeometry(true, s).wheel_distance, 0.21);
  EXPECT_DOUBLE_EQ(simulatedGeometry(false, s).wheel_distance, 0.195);
  s.max_wheel_speed = 1.5;
  EXPECT_DOUBLE_EQ(simulatedGeometry(false, s).max_wheel_speed, 1.5);
}

TEST(RobotServerSettings, FindsTheOwnBoardOnSimBoards) {
  auto board = [](int team, int robot, std::string port, bool keeper) {
    msg::SimBoard b;
    b.team(static_cast<std::uint8_t>(team));
    b.robot(static_cast<std::uint8_t>(robot));
    b.port(std::move(port));
    b.goalkeeper(keeper);
    return b;
  };
  const std::vector<msg::SimBoard> boards = {board(0, 1, "/dev/pts/3", true),
                                             board(1, 2, "/dev/pts/4", false),
                                             board(0, 2, "", false),
                                             board(0, 2, "/dev/pts/5", false)};
  const auto mine = findSimBoard(boards, 0, 2);
  ASSERT_TRUE(mine.has_value());
  EXPECT_EQ(mine->port, "/dev/pts/5");
  EXPECT_FALSE(mine->goalkeeper);
  const auto keeper = findSimBoard(boards, 0, 1);
  ASSERT_TRUE(keeper.has_value());
  EXPECT_TRUE(keeper->goalkeeper);
  EXPECT_FALSE(findSimBoard(boards, 1, 1).has_value());
  EXPECT_FALSE(findSimBoard({board(0, 3, "", false)}, 0, 3).has_value()) << "no port: not usable";
}

}  // namespace
}  // namespace omni::robot_server

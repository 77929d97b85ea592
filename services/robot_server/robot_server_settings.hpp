#pragma once
// The robot server's configuration keys (section robot_server of deploy/config/robot.yaml)
// and how they become a RobotServerConfig, plus the choice of the emulated board from
// sim/boards in simulation.
//
//   robot_server.device              string, /dev/ttyUSB0   serial port (--port PATH overrides)
//   robot_server.baud                int, 57600             9600 | 19200 | 38400 | 57600 | 115200 | 230400
//   robot_server.wheel_distance      0.1..0.5, 0.195        L_w [m] of the real base (--sim: from sim/boards)
//   robot_server.max_wheel_speed     0.1..1.9, 1.9          wheel limit [m/s] of the allocation
//   robot_server.priority            translation|rotation   saturation priority (ch. 3.5.2)
//   robot_server.command_timeout_ms  20..2000, 100          no valid command this long → SV 0 0 0
//   robot_server.answer_wait_ms      0..1000, 50            lockstep: wall-clock bound on the wait
//                                                           for the board's answer to a cycle
//   robot_server.sim_board_timeout_s 0.1..600, 60           --sim: how long to wait for sim/boards
//                                                           (a match starts tens of processes at once)
//   robot_server.idle_answer_grace_ms 0..1000, 10           lockstep: wall-clock wait of a tick
//                                                           without a command before SV 0 0 0

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "msg/sim.h"
#include "robot_server/robot_server.hpp"

namespace omni::robot_server {

void declareRobotServerKeys(frame::ConfigSchema& schema);

struct RobotServerSettings {
  std::string device;
  int baud = 57600;
  double wheel_distance = 0.195;
  double max_wheel_speed = 1.9;
  core::MotionPriority priority = core::MotionPriority::kTranslation;
  std::chrono::milliseconds command_timeout{100};
  std::chrono::milliseconds answer_wait{50};
  std::chrono::milliseconds idle_answer_grace{10};
  std::chrono::milliseconds sim_board_timeout{60000};
};

/// Reads the keys declared by declareRobotServerKeys.
RobotServerSettings readRobotServerSettings(const frame::Config& config);

/// The base of a real robot from the settings (δ = 30°).
core::RobotGeometry configuredGeometry(const RobotServerSettings& settings);
/// The base of a simulated robot: the goalkeeper's or the field player's, with the configured
/// wheel limit when it is lower.
core::RobotGeometry simulatedGeometry(bool goalkeeper, const RobotServerSettings& settings);

/// The logic's configuration for this process.
RobotServerConfig makeRobotServerConfig(const RobotServerSettings& settings,
                                        const frame::FrameSettings& frame,
                                        const core::RobotGeometry& geometry);

/// Where this robot's emulated board is.
struct SimBoardChoice {
  std::string port;
  bool goalkeeper = false;
};

/// The sim/boards entry of (team, robot) among `boards`, if one with a non-empty port is there.
std::optional<SimBoardChoice> findSimBoard(const std::vector<msg::SimBoard>& boards, int team,
                                           int robot);

}  // namespace omni::robot_server

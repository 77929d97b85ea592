#pragma once
// The configuration keys every process of the stack shares, and the section names of the
// processes, so several processes can read one file (deploy/config/robot.yaml):
//
//   team.slot   int 0..1, default 0   the team's slot in the match; selects the team DDS domain
//   team.name   string, default "omniteam"   shown in logs and health reports
//   robot       int 1..8              the robot's number in its team (required for robot
//                                     processes, optional otherwise)
//   time.mode   realtime|lockstep, default realtime   DESIGN §4
//
// Each process declares its own keys under a section named after it ("tactics.controller"), and
// skips the sections of the other processes.

#include <string>
#include <vector>

#include "frame/clock.hpp"
#include "frame/config.hpp"

namespace omni::frame {

/// What a process belongs to: one robot, one team (referee_bridge), or the field (field_sim).
enum class ServiceScope { Robot, Team, Field };

/// The values of the shared keys, read from a validated Config.
struct FrameSettings {
  ServiceScope scope = ServiceScope::Robot;
  int team_slot = 0;      ///< 0 or 1 (idl/basic_types.idl: team)
  std::string team_name;  ///< for logs
  int robot = 0;          ///< 1..8; 0 (TEAM_LEVEL_ROBOT) for team- and field-level processes
  TimeMode time_mode = TimeMode::Realtime;
};

/// The section names of the stack's processes (DESIGN §2): image_server, image_processor,
/// environment_model, tactics, robot_server, comm_server, referee_bridge, field_sim. A new
/// process adds its name here.
const std::vector<std::string>& serviceSections();

/// Declares team.slot, team.name, robot and time.mode; `robot` is required for Robot scope.
void declareFrameKeys(ConfigSchema& schema, ServiceScope scope);

/// Reads the shared keys from `config` (declared by declareFrameKeys).
FrameSettings readFrameSettings(const Config& config, ServiceScope scope);

}  // namespace omni::frame

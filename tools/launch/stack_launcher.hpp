#pragma once
// Starts a simulation as real processes: field_sim plus, per robot, the processes of its stack
// (deploy/robot_processes), all on one block of DDS domains, in lockstep unless told otherwise.
// StackLauncher does both at once; startFieldSim/startRobot let a launcher (omni-match) put other
// processes in between. Everything stops when the group goes out of scope.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/pose2.hpp"
#include "process_group.hpp"

namespace omni::tools {

struct SimRobot {
  int team = 0;
  int robot = 1;
  core::Pose2 start;
  std::vector<std::string> overrides;  ///< extra --set KEY=VALUE for every process of the robot
};

struct LaunchOptions {
  std::filesystem::path bin_dir;             ///< where field_sim and the services are
  int domain_offset = 0;
  std::vector<SimRobot> robots;
  std::vector<std::string> field_overrides;  ///< extra --set for field_sim
  std::filesystem::path log_dir;             ///< each process's stderr goes to <name>.log here
  std::string log_level = "warn";
  std::string time_mode = "lockstep";        ///< time.mode of every process: lockstep | realtime
};

/// The per-robot processes, in start order (deploy/robot_processes, read at build time).
const std::vector<std::string>& robotProcessNames();
/// "tactics_t0r1": the name a robot's process has in the group.
std::string robotProcessTag(const std::string& process, int team, int robot);
/// OMNI_DOMAIN_OFFSET for the children.
std::map<std::string, std::string> launchEnvironment(const LaunchOptions& options);

/// field_sim's arguments: every robot of `options` on the field with its start pose.
std::vector<std::string> fieldSimArgs(const LaunchOptions& options);
/// The arguments of one process of a robot's stack.
std::vector<std::string> robotProcessArgs(const LaunchOptions& options, const SimRobot& robot,
                                          const std::string& process);
void startFieldSim(ProcessGroup& group, const LaunchOptions& options);
void startRobot(ProcessGroup& group, const LaunchOptions& options, const SimRobot& robot);

class StackLauncher {
 public:
  explicit StackLauncher(const LaunchOptions& options);
  /// SIGTERM to every process (robots first, field_sim last), then reaped.
  ~StackLauncher() = default;
  /// Names of processes that have exited already (a crash shows here).
  std::vector<std::string> exited() { return group_.exited(); }
  /// Sends `signal` to the process named like exited() reports it (e.g. "tactics_t0r1");
  /// false if there is none.
  bool signal(const std::string& name, int signal) { return group_.signal(name, signal); }
  ProcessGroup& group() { return group_; }

 private:
  ProcessGroup group_;
};

/// The directory of the running executable (build/bin for the tools).
std::filesystem::path executableDir();

}  // namespace omni::tools

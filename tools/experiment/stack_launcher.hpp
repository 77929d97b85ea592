#pragma once
// Starts a simulation as real processes: field_sim plus, per robot, the six processes of its
// stack, all in lockstep on one block of DDS domains. Stops them all when it goes out of scope.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/pose2.hpp"
#include "process/child_process.hpp"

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
};

/// The six per-robot processes, in start order.
const std::vector<std::string>& robotProcessNames();

class StackLauncher {
 public:
  explicit StackLauncher(const LaunchOptions& options);
  /// SIGTERM to every process (robots first, field_sim last), then reaped.
  ~StackLauncher();
  /// Names of processes that have exited already (a crash shows here).
  std::vector<std::string> exited();
  /// Sends `signal` to the process named like exited() reports it (e.g. "tactics_t0r1");
  /// false if there is none.
  bool signal(const std::string& name, int signal);

 private:
  struct Proc {
    std::string name;
    std::unique_ptr<process::ChildProcess> child;
  };
  std::vector<Proc> procs_;
};

/// The directory of the running executable (build/bin for the tools).
std::filesystem::path executableDir();

}  // namespace omni::tools

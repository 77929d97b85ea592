#pragma once
// A named group of child processes sharing one environment and one log directory: started one by
// one, watched for early exits, and stopped together (SIGTERM to all, SIGKILL after a grace time).

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "process/child_process.hpp"

namespace omni::tools {

/// How a group ended: who exited cleanly, who had to be killed, who failed.
struct StopReport {
  int stopped = 0;                    ///< exited with status 0 after SIGTERM
  std::vector<std::string> killed;    ///< still running after the grace time: SIGKILL
  std::vector<std::string> failed;    ///< "name: exited with 3" for any other ending
  bool clean() const { return killed.empty() && failed.empty(); }
};

class ProcessGroup {
 public:
  /// Every child gets the caller's environment plus `env`; its stderr goes to <log_dir>/<name>.log.
  ProcessGroup(std::map<std::string, std::string> env, std::filesystem::path log_dir);
  /// Stops whatever still runs (stopAll with 3 s of grace).
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  /// Starts `program` as `name` (unique in the group). Throws std::system_error if it cannot.
  void start(const std::string& name, const std::filesystem::path& program,
             const std::vector<std::string>& args);
  /// Names of processes that have ended already (a crash shows here), in start order.
  std::vector<std::string> exited();
  /// Sends `signal` to the process `name`; false if there is none or it has ended.
  bool signal(const std::string& name, int signal);
  /// SIGTERM to every running process (the last started first), waits up to `grace` for all,
  /// SIGKILLs the rest. A process that had ended before counts as failed unless it exited with 0.
  StopReport stopAll(std::chrono::milliseconds grace);

  const std::filesystem::path& logDir() const { return log_dir_; }
  std::filesystem::path logOf(const std::string& name) const { return log_dir_ / (name + ".log"); }
  std::size_t size() const { return procs_.size(); }

 private:
  struct Proc {
    std::string name;
    std::unique_ptr<process::ChildProcess> child;
    std::optional<int> status;   ///< set once it has been reaped
    bool terminated = false;     ///< we sent SIGTERM
  };
  std::map<std::string, std::string> env_;
  std::filesystem::path log_dir_;
  std::vector<Proc> procs_;
};

}  // namespace omni::tools

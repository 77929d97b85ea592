#pragma once
// A child process (tests, experiment tools, launchers): spawned with arguments and extra environment,
// stopped by a signal, and killed if its owner ends early.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace omni::process {

/// A program started with posix_spawn. The destructor ends and reaps a child that is still
/// running (SIGTERM, then SIGKILL after 3 s), so a failed assertion or an aborted run never leaves a process behind.
class ChildProcess {
 public:
  /// Starts `program` with `args` (argv[1..]) and the test's environment plus `env` (which
  /// overrides variables of the same name); the child's stderr goes to `stderr_path` when it is
  /// not empty. Throws std::system_error when the spawn fails.
  ChildProcess(const std::string& program, const std::vector<std::string>& args,
               const std::map<std::string, std::string>& env = {},
               const std::string& stderr_path = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  /// Waits up to `timeout` for the child to end; its waitpid status, or nothing on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  /// Sends `signal`, then waits like wait().
  std::optional<int> stop(int signal, std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// "exited with 0", "killed by signal 15", ... for assertion messages.
std::string describeStatus(const std::optional<int>& status);
/// Whether the status says: exited normally with `code`.
bool exitedWith(const std::optional<int>& status, int code);

}  // namespace omni::process

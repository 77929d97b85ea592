#include "process_group.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <stdexcept>

namespace omni::tools {

ProcessGroup::ProcessGroup(std::map<std::string, std::string> env, std::filesystem::path log_dir)
    : env_(std::move(env)), log_dir_(std::move(log_dir)) {
  std::filesystem::create_directories(log_dir_);
}

ProcessGroup::~ProcessGroup() { stopAll(std::chrono::milliseconds(3000)); }

void ProcessGroup::start(const std::string& name, const std::filesystem::path& program,
                         const std::vector<std::string>& args) {
  for (const Proc& p : procs_) {
    if (p.name == name) throw std::invalid_argument("process group: '" + name + "' started twice");
  }
  Proc p;
  p.name = name;
  p.child = std::make_unique<process::ChildProcess>(program.string(), args, env_, logOf(name).string());
  procs_.push_back(std::move(p));
}

std::vector<std::string> ProcessGroup::exited() {
  std::vector<std::string> out;
  for (Proc& p : procs_) {
    if (!p.status) p.status = p.child->wait(std::chrono::milliseconds(0));
    if (p.status) out.push_back(p.name);
  }
  return out;
}

bool ProcessGroup::signal(const std::string& name, int sig) {
  for (Proc& p : procs_) {
    if (p.name != name) continue;
    if (!p.status) p.status = p.child->wait(std::chrono::milliseconds(0));
    return !p.status && ::kill(p.child->pid(), sig) == 0;
  }
  return false;
}

StopReport ProcessGroup::stopAll(std::chrono::milliseconds grace) {
  StopReport report;
  for (auto it = procs_.rbegin(); it != procs_.rend(); ++it) {
    if (!it->status) it->status = it->child->wait(std::chrono::milliseconds(0));
    if (!it->status && !it->terminated) {
      ::kill(it->child->pid(), SIGTERM);
      it->terminated = true;
    }
  }
  const auto until = std::chrono::steady_clock::now() + grace;
  for (auto it = procs_.rbegin(); it != procs_.rend(); ++it) {
    if (!it->status) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          until - std::chrono::steady_clock::now());
      it->status = it->child->wait(std::max(left, std::chrono::milliseconds(0)));
    }
    if (!it->status) {
      it->status = it->child->stop(SIGKILL, std::chrono::milliseconds(2000));
      report.killed.push_back(it->name);
    } else if (process::exitedWith(it->status, 0)) {
      ++report.stopped;
    } else {
      report.failed.push_back(it->name + ": " + process::describeStatus(it->status));
    }
  }
  procs_.clear();
  return report;
}

}  // namespace omni::tools

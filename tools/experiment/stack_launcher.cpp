#include "stack_launcher.hpp"

#include <signal.h>
#include <unistd.h>

#include <sstream>
#include <system_error>

namespace omni::tools {
namespace {

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << '[';
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  s << ']';
  return s.str();
}

}  // namespace

const std::vector<std::string>& robotProcessNames() {
  static const std::vector<std::string> names{"robot_server",      "image_server", "image_processor",
                                              "environment_model", "tactics",      "comm_server"};
  return names;
}

StackLauncher::StackLauncher(const LaunchOptions& o) {
  const std::map<std::string, std::string> env{
      {"OMNI_DOMAIN_OFFSET", std::to_string(o.domain_offset)}};
  std::filesystem::create_directories(o.log_dir);

  std::vector<double> team0, team1, poses;
  for (const SimRobot& r : o.robots) (r.team == 0 ? team0 : team1).push_back(r.robot);
  for (int team = 0; team < 2; ++team) {
    for (const SimRobot& r : o.robots) {
      if (r.team != team) continue;
      poses.insert(poses.end(), {r.start.x, r.start.y, r.start.theta});
    }
  }
  std::vector<std::string> args{"--log-level", o.log_level, "--set", "time.mode=lockstep",
                                "--set", "field_sim.team0_robots=" + list(team0),
                                "--set", "field_sim.team1_robots=" + list(team1),
                                "--set", "field_sim.start_poses=" + list(poses)};
  for (const std::string& s : o.field_overrides) args.insert(args.end(), {"--set", s});
  procs_.push_back({"field_sim", std::make_unique<process::ChildProcess>(
                                     (o.bin_dir / "field_sim").string(), args, env,
                                     (o.log_dir / "field_sim.log").string())});

  for (const SimRobot& r : o.robots) {
    for (const std::string& name : robotProcessNames()) {
      std::vector<std::string> a{"--team", std::to_string(r.team), "--robot", std::to_string(r.robot),
                                 "--log-level", o.log_level, "--set", "time.mode=lockstep",
                                 "--set", "environment_model.start_pose=" +
                                              list({r.start.x, r.start.y, r.start.theta})};
      if (name == "robot_server" || name == "image_server") a.push_back("--sim");
      for (const std::string& s : r.overrides) a.insert(a.end(), {"--set", s});
      const std::string tag = name + "_t" + std::to_string(r.team) + "r" + std::to_string(r.robot);
      procs_.push_back({tag, std::make_unique<process::ChildProcess>(
                                 (o.bin_dir / name).string(), a, env,
                                 (o.log_dir / (tag + ".log")).string())});
    }
  }
}

StackLauncher::~StackLauncher() {
  for (auto it = procs_.rbegin(); it != procs_.rend(); ++it) ::kill(it->child->pid(), SIGTERM);
  for (auto it = procs_.rbegin(); it != procs_.rend(); ++it) {
    it->child->stop(SIGTERM, std::chrono::milliseconds(3000));
  }
}

std::vector<std::string> StackLauncher::exited() {
  std::vector<std::string> out;
  for (Proc& p : procs_) {
    if (p.child->wait(std::chrono::milliseconds(0))) out.push_back(p.name);
  }
  return out;
}

bool StackLauncher::signal(const std::string& name, int sig) {
  for (Proc& p : procs_) {
    if (p.name == name) return ::kill(p.child->pid(), sig) == 0;
  }
  return false;
}

std::filesystem::path executableDir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::system_error(ec, "cannot find the running executable");
  return self.parent_path();
}

}  // namespace omni::tools

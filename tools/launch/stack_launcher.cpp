#include "stack_launcher.hpp"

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

std::vector<std::string> split(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream in(csv);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& robotProcessNames() {
  static const std::vector<std::string> names = split(OMNI_ROBOT_PROCESSES);
  return names;
}

std::string robotProcessTag(const std::string& process, int team, int robot) {
  return process + "_t" + std::to_string(team) + "r" + std::to_string(robot);
}

std::map<std::string, std::string> launchEnvironment(const LaunchOptions& o) {
  return {{"OMNI_DOMAIN_OFFSET", std::to_string(o.domain_offset)}};
}

std::vector<std::string> fieldSimArgs(const LaunchOptions& o) {
  std::vector<double> team0, team1, poses;
  for (const SimRobot& r : o.robots) (r.team == 0 ? team0 : team1).push_back(r.robot);
  for (int team = 0; team < 2; ++team) {
    for (const SimRobot& r : o.robots) {
      if (r.team != team) continue;
      poses.insert(poses.end(), {r.start.x, r.start.y, r.start.theta});
    }
  }
  std::vector<std::string> args{"--log-level", o.log_level, "--set", "time.mode=" + o.time_mode,
                                "--set", "field_sim.team0_robots=" + list(team0),
                                "--set", "field_sim.team1_robots=" + list(team1),
                                "--set", "field_sim.start_poses=" + list(poses)};
  for (const std::string& s : o.field_overrides) args.insert(args.end(), {"--set", s});
  return args;
}

std::vector<std::string> robotProcessArgs(const LaunchOptions& o, const SimRobot& r,
                                          const std::string& name) {
  std::vector<std::string> a{"--team", std::to_string(r.team), "--robot", std::to_string(r.robot),
                             "--log-level", o.log_level, "--set", "time.mode=" + o.time_mode,
                             "--set", "environment_model.start_pose=" +
                                          list({r.start.x, r.start.y, r.start.theta})};
  if (name == "robot_server" || name == "image_server") a.push_back("--sim");
  for (const std::string& s : r.overrides) a.insert(a.end(), {"--set", s});
  return a;
}

void startFieldSim(ProcessGroup& group, const LaunchOptions& o) {
  group.start("field_sim", o.bin_dir / "field_sim", fieldSimArgs(o));
}

void startRobot(ProcessGroup& group, const LaunchOptions& o, const SimRobot& r) {
  for (const std::string& name : robotProcessNames()) {
    group.start(robotProcessTag(name, r.team, r.robot), o.bin_dir / name, robotProcessArgs(o, r, name));
  }
}

StackLauncher::StackLauncher(const LaunchOptions& o) : group_(launchEnvironment(o), o.log_dir) {
  startFieldSim(group_, o);
  for (const SimRobot& r : o.robots) startRobot(group_, o, r);
}

std::filesystem::path executableDir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::system_error(ec, "cannot find the running executable");
  return self.parent_path();
}

}  // namespace omni::tools

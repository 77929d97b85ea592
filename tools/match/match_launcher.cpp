#include "match_launcher.hpp"

#include <sstream>
#include <stdexcept>
#include <thread>

#include "dds/domains.hpp"
#include "dds/typed.hpp"
#include "msg/refereePubSubTypes.h"

namespace omni::tools {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

int refboxPortFor(int domain_offset) { return 28097 + domain_offset; }

MatchLauncher::MatchLauncher(MatchSetup setup)
    : setup_(std::move(setup)), group_(launchEnvironment(setup_.launch), setup_.launch.log_dir) {}

void MatchLauncher::requireBinary(const std::string& name) const {
  const auto path = setup_.launch.bin_dir / name;
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error(path.string() + " is not built (cmake --build build --target " + name + ")");
  }
}

void MatchLauncher::startFieldSim() {
  requireBinary("field_sim");
  tools::startFieldSim(group_, setup_.launch);
}

void MatchLauncher::startArbiter() {
  requireBinary("arbiter");
  // The arbiter's clock is the simulation's in both modes (sim/truth stamps).
  std::vector<std::string> args{"--log-level", setup_.launch.log_level, "--set", "time.mode=lockstep",
                                "--set", "arbiter.half_minutes=" + number(setup_.half_minutes)};
  for (const std::string& s : setup_.arbiter_sets) args.insert(args.end(), {"--set", s});
  group_.start("arbiter", setup_.launch.bin_dir / "arbiter", args);
}

void MatchLauncher::startRefbox() {
  requireBinary("omni-refbox");
  // Its final statistics go to a file: stdout is omni-match's result line.
  std::vector<std::string> args{"--port", std::to_string(setup_.refbox_port), "--log-level",
                                setup_.launch.log_level, "--stats-json", refboxStatsPath().string()};
  if (setup_.refbox_script.empty()) {
    // Calls wait until both teams are welcomed (the arbiter may call before the bridges are up).
    args.insert(args.end(), {"--auto", "--wait-teams", "2"});
  } else {
    args.insert(args.end(), {"--script", setup_.refbox_script});
  }
  group_.start("omni-refbox", setup_.launch.bin_dir / "omni-refbox", args);
}

void MatchLauncher::startBridge(int team, std::chrono::milliseconds timeout) {
  requireBinary("referee_bridge");
  const std::string name = "referee_bridge_t" + std::to_string(team);
  // The participant stays until the launcher goes, so that none comes and goes on the team
  // domain while the robots' comm_servers join it (as robot_server keeps its field participant).
  auto& participant = *team_participants_.emplace_back(
      std::make_unique<dds::Participant>(dds::teamDomain(team, setup_.launch.domain_offset)));
  dds::Reader<msg::RefereeState, msg::RefereeStatePubSubType> state(participant, dds::TopicId::RefereeState);
  group_.start(name, setup_.launch.bin_dir / "referee_bridge",
               {"--team", std::to_string(team), "--log-level", setup_.launch.log_level,
                "--refbox", "127.0.0.1:" + std::to_string(setup_.refbox_port)});
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (state.waitForData(std::chrono::milliseconds(100))) {
      for (const msg::RefereeState& s : state.takeAll()) {
        if (s.connected()) return;
      }
    }
    // The bridge, or omni-refbox (its port taken), or field_sim: nothing to wait for any more.
    for (const std::string& dead : group_.exited()) {
      throw std::runtime_error(dead + " exited (see " + group_.logOf(dead).string() + ")");
    }
  }
  throw std::runtime_error(name + " did not connect to omni-refbox on port " +
                           std::to_string(setup_.refbox_port) + " (see " + group_.logOf(name).string() + ")");
}

void MatchLauncher::startRobot(const SimRobot& robot) {
  for (const std::string& p : robotProcessNames()) requireBinary(p);
  tools::startRobot(group_, setup_.launch, robot);
}

void MatchLauncher::startRobots() {
  for (const SimRobot& r : setup_.launch.robots) startRobot(r);
}

void MatchLauncher::startAll() {
  startFieldSim();
  startArbiter();
  startRefbox();
  startBridge(0);
  startBridge(1);
  startRobots();
}

}  // namespace omni::tools

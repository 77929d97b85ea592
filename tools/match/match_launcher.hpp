#pragma once
// Starts a simulated match as real processes on one block of DDS domains, in this order:
// field_sim (both teams' robots), the arbiter, omni-refbox (--auto, or a script), the
// referee_bridge of team 0 and, once it is connected to the box, the one of team 1 (omni-refbox
// --auto maps the arbiter's team slot k to the k-th accepted connection), then every robot's
// stack (deploy/robot_processes). Each step can also be called alone (the match tests leave out
// the arbiter and play it themselves, or start a robot late). Everything stops when the
// launcher goes out of scope, or with stop().

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "process_group.hpp"
#include "stack_launcher.hpp"

namespace omni::tools {

struct MatchSetup {
  LaunchOptions launch;               ///< robots, field_sim overrides, bin_dir, domain offset, logs
  double half_minutes = 1.0;          ///< arbiter.half_minutes
  std::vector<std::string> arbiter_sets;  ///< extra KEY=VALUE for the arbiter
  int refbox_port = 28097;
  std::string refbox_script;          ///< empty: omni-refbox --auto (driven by the arbiter)
};

/// The RefBox port of a match on `domain_offset`: 28097 + offset, so that concurrent matches
/// (tests on disjoint domain blocks) never share a box.
int refboxPortFor(int domain_offset);

class MatchLauncher {
 public:
  explicit MatchLauncher(MatchSetup setup);

  void startFieldSim();
  void startArbiter();
  void startRefbox();
  /// Starts team `team`'s referee_bridge and waits (wall time, up to `timeout`) until its
  /// referee/state on the team domain says it is connected to the box. Throws
  /// std::runtime_error if it does not, or if any process of the group has exited meanwhile.
  void startBridge(int team, std::chrono::milliseconds timeout = std::chrono::seconds(60));
  void startRobot(const SimRobot& robot);
  void startRobots();
  /// All of the above in order.
  void startAll();

  const MatchSetup& setup() const { return setup_; }
  /// Where omni-refbox writes its statistics when it ends (worldstate counts, commands sent).
  std::filesystem::path refboxStatsPath() const { return group_.logDir() / "omni-refbox-stats.json"; }
  ProcessGroup& group() { return group_; }
  /// Names of processes that have ended already.
  std::vector<std::string> exited() { return group_.exited(); }
  /// Stops every process (SIGTERM, SIGKILL after `grace`).
  StopReport stop(std::chrono::milliseconds grace = std::chrono::seconds(10)) {
    return group_.stopAll(grace);
  }

 private:
  void requireBinary(const std::string& name) const;
  MatchSetup setup_;
  std::vector<std::unique_ptr<dds::Participant>> team_participants_;  ///< startBridge's
  ProcessGroup group_;
};

}  // namespace omni::tools

#pragma once
// What a simulated match consists of: the teams' sizes, every robot with its start pose and
// its processes' settings, and field_sim's settings. Pure data, no processes.
//
// Team 0 attacks the goal at +x, team 1 the goal at −x (both halves; field_sim never switches
// sides). Each team starts in its own half, its goalkeeper (robot 1, the goalkeeper base) on its
// goal line. A team of one robot has no goalkeeper: its robot is number 2, a field player.

#include <string>
#include <vector>

#include "stack_launcher.hpp"

namespace omni::tools {

struct MatchSize {
  int team0 = 1;
  int team1 = 0;
};

/// "1v0", "3v3": robots per team (0..5 each, team 0 at least 1). Throws std::invalid_argument.
MatchSize parseMatchSize(const std::string& text);
std::string toString(const MatchSize& size);

/// The robot numbers of a team of `count` robots: {2} for one, else 1..count.
std::vector<int> teamRobotNumbers(int count);
/// Where robot `robot` of `team` starts (world frame): its goal line for the goalkeeper, a
/// spread formation in the own half for field players; team 1 mirrors team 0 through the centre.
core::Pose2 matchStartPose(int team, int robot);

struct MatchPlanOptions {
  MatchSize size;
  int seed = 1;
  bool realtime = false;
  std::vector<std::string> robot_sets;  ///< extra KEY=VALUE for every robot process
  std::vector<std::string> field_sets;  ///< extra KEY=VALUE for field_sim
};

/// The robots (team 0 first) with their start poses and overrides (tactics.mode=play; the
/// goalkeeper's base), and field_sim's overrides (msl field, seed, goalkeeper 1, ball at the
/// centre spot); bin_dir, domain_offset and log_dir are left to the caller.
LaunchOptions matchLaunchOptions(const MatchPlanOptions& options);

}  // namespace omni::tools

#include "match_plan.hpp"

#include <array>
#include <cmath>
#include <regex>
#include <stdexcept>

namespace omni::tools {
namespace {

constexpr int kMaxPerTeam = 5;
constexpr int kGoalkeeper = 1;
constexpr double kHalfLength = 9.0;  // the msl field, 18 x 12 m

// Team 0's field players (robots 2..5): two in front near the centre circle (outside its 2 m
// radius), two behind; all in the own half (x < 0).
constexpr std::array<std::array<double, 2>, 4> kFieldPlayerSpots{
    {{-2.5, 1.5}, {-2.5, -1.5}, {-5.0, 3.0}, {-5.0, -3.0}}};

}  // namespace

MatchSize parseMatchSize(const std::string& text) {
  static const std::regex pattern("([0-9])v([0-9])");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) {
    throw std::invalid_argument("match size: expected NvM like 3v3, got '" + text + "'");
  }
  MatchSize s{std::stoi(m[1]), std::stoi(m[2])};
  if (s.team0 < 1 || s.team0 > kMaxPerTeam || s.team1 > kMaxPerTeam) {
    throw std::invalid_argument("match size: team 0 needs 1..5 robots and team 1 0..5, got '" + text + "'");
  }
  return s;
}

std::string toString(const MatchSize& s) { return std::to_string(s.team0) + "v" + std::to_string(s.team1); }

std::vector<int> teamRobotNumbers(int count) {
  if (count == 1) return {2};
  std::vector<int> out;
  for (int i = 1; i <= count; ++i) out.push_back(i);
  return out;
}

core::Pose2 matchStartPose(int team, int robot) {
  double x = -(kHalfLength - 0.5), y = 0.0;
  if (robot != kGoalkeeper) {
    const auto& spot = kFieldPlayerSpots.at(static_cast<std::size_t>(robot - 2));
    x = spot[0];
    y = spot[1];
  }
  if (team == 0) return {x, y, 0.0};
  return {-x, -y, M_PI};
}

LaunchOptions matchLaunchOptions(const MatchPlanOptions& o) {
  LaunchOptions l;
  l.time_mode = o.realtime ? "realtime" : "lockstep";
  const std::array<int, 2> counts{o.size.team0, o.size.team1};
  for (int team = 0; team < 2; ++team) {
    for (int id : teamRobotNumbers(counts[static_cast<std::size_t>(team)])) {
      SimRobot r;
      r.team = team;
      r.robot = id;
      r.start = matchStartPose(team, id);
      r.overrides = {"tactics.mode=play"};
      if (id == kGoalkeeper) r.overrides.push_back("tactics.base=goalkeeper");
      r.overrides.insert(r.overrides.end(), o.robot_sets.begin(), o.robot_sets.end());
      l.robots.push_back(r);
    }
  }
  l.field_overrides = {"field_sim.field=msl", "field_sim.seed=" + std::to_string(o.seed),
                       "field_sim.goalkeeper=" + std::to_string(kGoalkeeper),
                       "field_sim.ball=[0,0]",
                       // 2 x 5 robot stacks start on two cores: give the boards time.
                       "field_sim.startup_timeout_ms=180000"};
  l.field_overrides.insert(l.field_overrides.end(), o.field_sets.begin(), o.field_sets.end());
  return l;
}

}  // namespace omni::tools

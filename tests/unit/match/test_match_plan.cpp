#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "match_plan.hpp"

namespace omni::tools {
namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(MatchPlan, ParsesTheSizes) {
  EXPECT_EQ(parseMatchSize("1v0").team0, 1);
  EXPECT_EQ(parseMatchSize("1v0").team1, 0);
  EXPECT_EQ(parseMatchSize("3v3").team1, 3);
  EXPECT_EQ(parseMatchSize("5v5").team0, 5);
  EXPECT_EQ(toString(parseMatchSize("2v1")), "2v1");
  for (const char* bad : {"", "3", "3v", "v3", "0v1", "6v6", "3x3", "3v3 ", "10v1", "-1v0"}) {
    EXPECT_THROW(parseMatchSize(bad), std::invalid_argument) << bad;
  }
}

TEST(MatchPlan, RobotOneIsTheGoalkeeperUnlessATeamHasOneRobot) {
  EXPECT_EQ(teamRobotNumbers(1), std::vector<int>{2});
  EXPECT_EQ(teamRobotNumbers(3), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(teamRobotNumbers(0).empty());
}

TEST(MatchPlan, EveryTeamStartsInItsOwnHalfAndTheGoalkeepersAtTheirGoals) {
  const LaunchOptions l = matchLaunchOptions({parseMatchSize("5v5"), 7, false, {}, {}});
  ASSERT_EQ(l.robots.size(), 10u);
  std::set<std::pair<int, int>> ids;
  for (const SimRobot& r : l.robots) {
    ids.insert({r.team, r.robot});
    // Team 0 attacks +x: its own half is x < 0; team 1's is x > 0.
    if (r.team == 0) {
      EXPECT_LT(r.start.x, 0.0);
    } else {
      EXPECT_GT(r.start.x, 0.0);
    }
    EXPECT_LE(std::abs(r.start.x), 9.0);
    EXPECT_LE(std::abs(r.start.y), 6.0);
    // Outside the centre circle (2 m), so a kick-off starts from a legal position.
    EXPECT_GT(std::hypot(r.start.x, r.start.y), 2.0);
    EXPECT_NEAR(r.start.theta, r.team == 0 ? 0.0 : M_PI, 1e-12);  // facing the opponents' goal
    EXPECT_TRUE(has(r.overrides, "tactics.mode=play"));
    if (r.robot == 1) {
      EXPECT_NEAR(std::abs(r.start.x), 8.5, 1e-12);
      EXPECT_EQ(r.start.y, 0.0);
      EXPECT_TRUE(has(r.overrides, "tactics.base=goalkeeper"));
    } else {
      EXPECT_FALSE(has(r.overrides, "tactics.base=goalkeeper"));
    }
  }
  EXPECT_EQ(ids.size(), 10u);
  for (std::size_t i = 0; i < l.robots.size(); ++i) {
    for (std::size_t j = i + 1; j < l.robots.size(); ++j) {
      const auto& a = l.robots[i].start;
      const auto& b = l.robots[j].start;
      EXPECT_GT(std::hypot(a.x - b.x, a.y - b.y), 1.0) << i << " and " << j << " start too close";
    }
  }
}

TEST(MatchPlan, FieldSimGetsTheMslFieldTheSeedAndTheGoalkeeperBase) {
  MatchPlanOptions o{parseMatchSize("1v0"), 42, true, {"tactics.speed=1.5"}, {"field_sim.plant=identified"}};
  const LaunchOptions l = matchLaunchOptions(o);
  ASSERT_EQ(l.robots.size(), 1u);
  EXPECT_EQ(l.robots[0].robot, 2);
  EXPECT_EQ(l.time_mode, "realtime");
  EXPECT_TRUE(has(l.field_overrides, "field_sim.field=msl"));
  EXPECT_TRUE(has(l.field_overrides, "field_sim.seed=42"));
  EXPECT_TRUE(has(l.field_overrides, "field_sim.goalkeeper=1"));
  // The caller's settings come last, so they win.
  EXPECT_EQ(l.field_overrides.back(), "field_sim.plant=identified");
  EXPECT_EQ(l.robots[0].overrides.back(), "tactics.speed=1.5");
  EXPECT_EQ(matchLaunchOptions({parseMatchSize("1v1"), 1, false, {}, {}}).time_mode, "lockstep");
}

TEST(MatchPlan, FieldSimArgumentsListBothTeamsWithTheirPoses) {
  LaunchOptions l = matchLaunchOptions({parseMatchSize("2v1"), 1, false, {}, {}});
  const auto args = fieldSimArgs(l);
  EXPECT_TRUE(has(args, "field_sim.team0_robots=[1,2]"));
  EXPECT_TRUE(has(args, "field_sim.team1_robots=[2]"));
  EXPECT_TRUE(has(args, "time.mode=lockstep"));
  const auto robot = robotProcessArgs(l, l.robots[0], "robot_server");
  EXPECT_TRUE(has(robot, "--sim"));
  EXPECT_TRUE(has(robot, "tactics.mode=play"));
  EXPECT_FALSE(has(robotProcessArgs(l, l.robots[0], "tactics"), "--sim"));
}

TEST(MatchPlan, TheRobotProcessesAreDeployRobotProcesses) {
  // deploy/robot_processes, read at build time: the same list deploy/robot.sh starts.
  EXPECT_EQ(robotProcessNames(),
            (std::vector<std::string>{"robot_server", "image_server", "image_processor",
                                      "environment_model", "tactics", "comm_server"}));
  EXPECT_EQ(robotProcessTag("tactics", 1, 3), "tactics_t1r3");
}

}  // namespace
}  // namespace omni::tools

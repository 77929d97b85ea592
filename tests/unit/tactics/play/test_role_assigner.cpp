// RoleAssigner: the formation, the same assignment on every robot for the same data, stability
// against noise, a clearly better assignment after the hold time, membership changes at once.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "tactics/play/role_assigner.hpp"

namespace omni::tactics::play {
namespace {

RoleQuery query(std::vector<TeamMember> members, Vec2 ball, std::int64_t now_ns = 0) {
  RoleQuery q;
  q.members = std::move(members);
  q.ball = ball;
  q.own_goal = {-9.0, 0.0};
  q.now_ns = now_ns;
  return q;
}

int count(const Assignment& a, msg::Role role) {
  return static_cast<int>(std::count_if(a.begin(), a.end(),
                                        [&](const auto& e) { return e.second == role; }));
}

TEST(RoleAssigner, FormationByTeamSize) {
  RoleAssigner r(1, 0.5, 500'000'000);
  const Assignment one = r.best(query({{1, {-8.5, 0}}}, {0, 0}));
  EXPECT_EQ(one.at(1), msg::ROLE_GOALKEEPER);
  const Assignment three = r.best(query({{1, {-8.5, 0}}, {2, {-1, 0}}, {3, {-4, 2}}}, {0, 0}));
  EXPECT_EQ(three.at(1), msg::ROLE_GOALKEEPER);
  EXPECT_EQ(three.at(2), msg::ROLE_ATTACKER);
  EXPECT_EQ(three.at(3), msg::ROLE_SUPPORTER);
  const Assignment five = r.best(
      query({{1, {-8.5, 0}}, {2, {-1, 0}}, {3, {-4, 2}}, {4, {-6, -1}}, {5, {-3, -3}}}, {0, 0}));
  EXPECT_EQ(count(five, msg::ROLE_GOALKEEPER), 1);
  EXPECT_EQ(count(five, msg::ROLE_ATTACKER), 1);
  EXPECT_EQ(count(five, msg::ROLE_SUPPORTER), 1);
  EXPECT_EQ(count(five, msg::ROLE_DEFENDER), 2);
  EXPECT_EQ(five.at(4), msg::ROLE_DEFENDER);  // nearest to the own goal
  RoleAssigner no_keeper(0, 0.5, 500'000'000);
  EXPECT_EQ(no_keeper.best(query({{1, {-8.5, 0}}}, {0, 0})).at(1), msg::ROLE_ATTACKER);
}

TEST(RoleAssigner, EveryRobotComputesTheSameAssignmentFromTheSameData) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-9.0, 9.0), y(-6.0, 6.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<TeamMember> members;
    for (int id = 1; id <= 5; ++id) members.push_back({id, {x(rng), y(rng)}});
    if (trial % 3 == 0) members[3].position = members[2].position;  // exact ties
    const Vec2 ball(x(rng), y(rng));
    std::optional<Assignment> reference;
    for (int robot = 1; robot <= 5; ++robot) {
      // Each robot lists itself first and its mates in the order they arrived.
      std::vector<TeamMember> view = members;
      std::rotate(view.begin(), view.begin() + (robot - 1), view.end());
      std::shuffle(view.begin() + 1, view.end(), rng);
      RoleAssigner assigner(1, 0.5, 500'000'000);
      const Assignment a = assigner.assign(query(view, ball));
      if (!reference) reference = a;
      EXPECT_EQ(a, *reference) << "trial " << trial << " robot " << robot;
    }
  }
}

TEST(RoleAssigner, SmallNoiseNeverChangesTheAssignment) {
  RoleAssigner r(1, 0.5, 500'000'000);
  // Robots 2 and 3 almost equally far from the ball: a flicker magnet.
  const std::vector<TeamMember> base{{1, {-8.5, 0}}, {2, {-2.0, 0.5}}, {3, {-2.0, -0.55}},
                                     {4, {-6.0, 0.0}}};
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  const Assignment first = r.assign(query(base, {0, 0}, 0));
  for (std::int64_t k = 1; k <= 500; ++k) {
    std::vector<TeamMember> m = base;
    for (TeamMember& t : m) t.position += Vec2(noise(rng), noise(rng));
    EXPECT_EQ(r.assign(query(m, Vec2(noise(rng), noise(rng)), k * 20'000'000)), first) << k;
  }
}

TEST(RoleAssigner, AClearlyBetterAssignmentWinsAfterTheHoldTime) {
  RoleAssigner r(1, 0.5, 500'000'000);
  const std::vector<TeamMember> start{{1, {-8.5, 0}}, {2, {-1, 0}}, {3, {-5, 0}}};
  EXPECT_EQ(r.assign(query(start, {0, 0}, 0)).at(2), msg::ROLE_ATTACKER);
  // The ball goes to robot 3.
  const Vec2 ball(-5.0, 0.3);
  std::int64_t t = 20'000'000;
  for (; t < 500'000'000; t += 20'000'000) {
    EXPECT_EQ(r.assign(query(start, ball, t)).at(2), msg::ROLE_ATTACKER) << t;
  }
  for (; t <= 540'000'000; t += 20'000'000) r.assign(query(start, ball, t));
  EXPECT_EQ(r.roleOf(3), msg::ROLE_ATTACKER);
  EXPECT_EQ(r.roleOf(2), msg::ROLE_SUPPORTER);
}

TEST(RoleAssigner, ARobotLeavingReassignsAtOnce) {
  RoleAssigner r(1, 0.5, 500'000'000);
  r.assign(query({{1, {-8.5, 0}}, {2, {-1, 0}}, {3, {-5, 0}}}, {0, 0}, 0));
  ASSERT_EQ(r.roleOf(2), msg::ROLE_ATTACKER);
  r.assign(query({{1, {-8.5, 0}}, {3, {-5, 0}}}, {0, 0}, 20'000'000));
  EXPECT_EQ(r.roleOf(3), msg::ROLE_ATTACKER);
  EXPECT_EQ(r.roleOf(2), msg::ROLE_NONE);
}

}  // namespace
}  // namespace omni::tactics::play

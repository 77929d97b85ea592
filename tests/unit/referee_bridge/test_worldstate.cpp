// WorldstateBuilder: the JSON the RefBox validates (refbox/MSLWMD-schema.json), built from the
// team mates' states; invalid and stale mates.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "referee_bridge/worldstate.hpp"

namespace omni::referee_bridge {
namespace {

using nlohmann::json;
constexpr std::int64_t kSecond = 1'000'000'000;

json schema() {
  std::ifstream in(OMNI_REFBOX_SCHEMA);
  return json::parse(in);
}

msg::TeamMateState mate(int robot, double x, double y, double theta, std::int64_t stamp) {
  msg::TeamMateState m;
  m.team(0);
  m.robot(static_cast<std::uint8_t>(robot));
  m.stamp_ns(stamp);
  m.pose(msg::Pose2D{});
  m.pose().x(x);
  m.pose().y(y);
  m.pose().theta(theta);
  m.target().x(x + 1);
  m.target().y(y - 1);
  m.role(msg::ROLE_SUPPORTER);
  m.intention(msg::INTENTION_MOVE);
  return m;
}

// The RefBox's own checks (REFBOX.md) and the schema's required keys and types.
void expectValid(const json& w) {
  const json s = schema();
  for (const auto& key : s["required"]) EXPECT_TRUE(w.contains(key.get<std::string>())) << key;
  EXPECT_EQ(w["type"], "worldstate");
  EXPECT_TRUE(w["ageMs"].is_number_integer());
  EXPECT_TRUE(w["teamName"].is_string());
  EXPECT_TRUE(w["intention"].is_string());
  for (const char* list : {"robots", "balls", "obstacles"}) EXPECT_TRUE(w[list].is_array());
  const json& robot_props = s["properties"]["robots"]["items"]["properties"];
  for (const json& r : w["robots"]) {
    for (auto it = r.begin(); it != r.end(); ++it) {
      ASSERT_TRUE(robot_props.contains(it.key())) << it.key();
      const std::string type = robot_props[it.key()]["type"];
      if (type == "number") {
        EXPECT_TRUE(it->is_number()) << it.key();
      }
      if (type == "string") {
        EXPECT_TRUE(it->is_string()) << it.key();
      }
      if (type == "array") {
        ASSERT_TRUE(it->is_array()) << it.key();
        EXPECT_EQ(it->size(), 3u) << it.key();
        for (const json& v : *it) EXPECT_TRUE(v.is_number()) << it.key();
      }
    }
  }
  const json& ball_props = s["properties"]["balls"]["items"]["properties"];
  for (const json& b : w["balls"]) {
    for (auto it = b.begin(); it != b.end(); ++it) EXPECT_TRUE(ball_props.contains(it.key()));
    EXPECT_EQ(b["position"].size(), 3u);
    EXPECT_EQ(b["velocity"].size(), 3u);
  }
}

TEST(Worldstate, WithoutMatesItIsStillAValidMessage) {
  WorldstateBuilder b("attempto", 0, kSecond);
  const json w = b.build(5 * kSecond);
  expectValid(w);
  EXPECT_EQ(w["teamName"], "attempto");
  EXPECT_EQ(w["intention"], "idle");
  EXPECT_EQ(w["ageMs"], 0);
  EXPECT_TRUE(w["robots"].empty());
  EXPECT_EQ(json::parse(b.text(5 * kSecond)), w);  // compact text of the same
}

TEST(Worldstate, RobotsBallAndTheAttackersIntention) {
  WorldstateBuilder b("attempto", 0, kSecond);
  msg::TeamMateState keeper = mate(1, -8.5, 0.0, 0.0, 100);
  keeper.role(msg::ROLE_GOALKEEPER);
  keeper.intention(msg::INTENTION_BLOCK);
  keeper.ball().valid(true);
  keeper.ball().position().x(1.0);
  keeper.ball().confidence(0.4);
  msg::TeamMateState attacker = mate(3, 2.0, 1.0, 1.5, 100);
  attacker.role(msg::ROLE_ATTACKER);
  attacker.intention(msg::INTENTION_DRIBBLE);
  attacker.ball().valid(true);
  attacker.ball().position().x(2.2);
  attacker.ball().position().y(1.0);
  attacker.ball().velocity().x(0.5);
  attacker.ball().confidence(0.9);
  ASSERT_FALSE(b.onTeamMate(keeper, 10 * kSecond));
  ASSERT_FALSE(b.onTeamMate(attacker, 10 * kSecond + 200'000'000));
  const json w = b.build(10 * kSecond + 450'000'000);
  expectValid(w);
  EXPECT_EQ(w["intention"], "dribble");
  EXPECT_EQ(w["ageMs"], 250);
  ASSERT_EQ(w["robots"].size(), 2u);
  const json& r1 = w["robots"][0];
  EXPECT_EQ(r1["id"], 1);
  EXPECT_EQ(r1["pose"], json::array({-8.5, 0.0, 0.0}));
  EXPECT_EQ(r1["targetPose"], json::array({-7.5, -1.0, 0.0}));
  EXPECT_EQ(r1["intention"], "block");
  EXPECT_EQ(r1["ballEngaged"], 0);
  const json& r3 = w["robots"][1];
  EXPECT_EQ(r3["id"], 3);
  EXPECT_EQ(r3["ballEngaged"], 1);
  ASSERT_EQ(w["balls"].size(), 1u);  // the most confident estimate
  EXPECT_EQ(w["balls"][0]["position"], json::array({2.2, 1.0, 0.0}));
  EXPECT_EQ(w["balls"][0]["velocity"], json::array({0.5, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(w["balls"][0]["confidence"].get<double>(), 0.9);
  EXPECT_TRUE(w["obstacles"].empty());
}

TEST(Worldstate, VelocityFromTheLastTwoPoses) {
  WorldstateBuilder b("t", 0, kSecond);
  ASSERT_FALSE(b.onTeamMate(mate(2, 0.0, 0.0, 3.1, 0), 0));
  ASSERT_FALSE(b.onTeamMate(mate(2, 0.1, -0.2, -3.1, 100'000'000), 1));  // 0.1 s later
  const json v = b.build(2)["robots"][0]["velocity"];
  EXPECT_NEAR(v[0].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(v[1].get<double>(), -2.0, 1e-9);
  EXPECT_NEAR(v[2].get<double>(), (2 * M_PI - 6.2) / 0.1, 1e-6);       // across ±π
  ASSERT_FALSE(b.onTeamMate(mate(2, 5.0, 0.0, 0.0, 3 * kSecond), 3));  // a gap: unknown
  EXPECT_EQ(b.build(4)["robots"][0]["velocity"], json::array({0.0, 0.0, 0.0}));
}

TEST(Worldstate, StaleMatesExpireAfterTheLifespan) {
  WorldstateBuilder b("t", 0, kSecond);
  ASSERT_FALSE(b.onTeamMate(mate(1, 0, 0, 0, 0), 0));
  ASSERT_FALSE(b.onTeamMate(mate(2, 0, 0, 0, 0), kSecond / 2));
  EXPECT_EQ(b.build(kSecond)["robots"].size(), 2u);
  const json w = b.build(kSecond + kSecond / 4);
  ASSERT_EQ(w["robots"].size(), 1u);
  EXPECT_EQ(w["robots"][0]["id"], 2);
  EXPECT_EQ(b.build(3 * kSecond)["robots"].size(), 0u);
}

TEST(Worldstate, InvalidMatesAreRefused) {
  WorldstateBuilder b("t", 0, kSecond);
  msg::TeamMateState other = mate(1, 0, 0, 0, 0);
  other.team(1);
  EXPECT_TRUE(b.onTeamMate(other, 0));
  EXPECT_TRUE(b.onTeamMate(mate(0, 0, 0, 0, 0), 0));
  EXPECT_TRUE(b.onTeamMate(mate(9, 0, 0, 0, 0), 0));
  EXPECT_TRUE(b.onTeamMate(mate(1, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0), 0));
  EXPECT_TRUE(b.onTeamMate(mate(1, 0, std::numeric_limits<double>::infinity(), 0, 0), 0));
  msg::TeamMateState ball = mate(1, 0, 0, 0, 0);
  ball.ball().valid(true);
  ball.ball().confidence(2.0);
  EXPECT_TRUE(b.onTeamMate(ball, 0));
  EXPECT_EQ(b.mates(), 0u);
  expectValid(b.build(0));
}

TEST(Worldstate, ANonUtf8TeamNameStillMakesValidJsonText) {
  WorldstateBuilder b(std::string("t\xff"), 0, kSecond);
  const json w = json::parse(b.text(0));
  EXPECT_TRUE(w["teamName"].is_string());
}

TEST(Worldstate, IntentionNames) {
  EXPECT_EQ(intentionName(msg::INTENTION_IDLE), "idle");
  EXPECT_EQ(intentionName(msg::INTENTION_PASS), "pass");
  EXPECT_EQ(intentionName(msg::INTENTION_SHOOT), "shoot");
  EXPECT_EQ(intentionName(msg::INTENTION_RECEIVE), "receive");
}

}  // namespace
}  // namespace omni::referee_bridge

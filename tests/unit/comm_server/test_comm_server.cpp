// CommServer without DDS: the own state's rate limit by message stamps, intents in the state,
// the echo filter, validation of everything that crosses, the referee relay, team traffic.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "comm_server/comm_server.hpp"
#include "comm_server/comm_server_settings.hpp"
#include "frame/cli.hpp"

namespace omni::comm_server {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr int kTeam = 1;
constexpr int kRobot = 3;
const double kNan = std::numeric_limits<double>::quiet_NaN();

msg::WorldModel world(std::int64_t stamp, double x = 1.0, double y = -2.0, double theta = 0.5) {
  msg::WorldModel m;
  m.team(kTeam);
  m.robot(kRobot);
  m.stamp_ns(stamp);
  m.pose().pose().x(x);
  m.pose().pose().y(y);
  m.pose().pose().theta(theta);
  m.ball().valid(true);
  m.ball().position().x(3.0);
  m.ball().position().y(0.5);
  m.ball().velocity().x(-1.0);
  m.ball().confidence(0.8);
  return m;
}

msg::TeamIntent intent(std::int64_t stamp, msg::Role role = msg::ROLE_ATTACKER,
                       msg::Intention intention = msg::INTENTION_SHOOT) {
  msg::TeamIntent m;
  m.robot(kRobot);
  m.stamp_ns(stamp);
  m.role(role);
  m.intention(intention);
  m.target().x(9.0);
  m.target().y(0.0);
  return m;
}

msg::TeamMateState mate(int robot, std::int64_t stamp = 100 * kMs) {
  msg::TeamMateState m;
  m.team(kTeam);
  m.robot(static_cast<std::uint8_t>(robot));
  m.stamp_ns(stamp);
  m.pose().x(-3.0);
  m.pose().y(1.0);
  m.pose().theta(-1.0);
  m.role(msg::ROLE_DEFENDER);
  m.intention(msg::INTENTION_BLOCK);
  m.target().x(-8.0);
  return m;
}

msg::RefereeState referee() {
  msg::RefereeState m;
  m.stamp_ns(5 * kMs);
  m.stage(msg::STAGE_FIRST_HALF);
  m.last_command(msg::COMMAND_KICKOFF);
  m.command_target_team(1);
  m.score()[0] = 2;
  m.score()[1] = 1;
  m.set_piece_owner(1);
  m.set_piece(msg::COMMAND_KICKOFF);
  m.command_counter(17);
  return m;
}

class CommServerTest : public ::testing::Test {
 protected:
  CommServerTest() : server(CommServerConfig{kTeam, kRobot, 10.0, 1000 * kMs}, health) {}
  std::uint64_t counter(std::string_view name) const { return health.snapshot(0).counter(name); }

  frame::HealthStats health{"comm_server"};
  CommServer server;
};

TEST_F(CommServerTest, OwnStateIsRateLimitedByMessageStamps) {
  std::vector<std::int64_t> sent;
  for (std::int64_t t = 0; t < 2000 * kMs; t += 20 * kMs) {  // world models at 50 Hz
    const auto out = server.onWorldModel(world(t));
    EXPECT_FALSE(out.rejected);
    if (out.message) sent.push_back(out.message->stamp_ns());
  }
  ASSERT_EQ(sent.size(), 20u) << "10 Hz over 2 s";
  for (std::size_t i = 1; i < sent.size(); ++i) EXPECT_GE(sent[i] - sent[i - 1], 100 * kMs);
  EXPECT_EQ(sent[0], 0);
  EXPECT_EQ(sent[1], 100 * kMs);
}

TEST(CommServerRate, LowerRateAndItsBounds) {
  frame::HealthStats health("comm_server");
  CommServer slow(CommServerConfig{kTeam, kRobot, 2.0, 1000 * kMs}, health);
  int sent = 0;
  for (std::int64_t t = 0; t < 2000 * kMs; t += 20 * kMs) sent += slow.onWorldModel(world(t)).message ? 1 : 0;
  EXPECT_EQ(sent, 4);
  EXPECT_THROW(CommServer(CommServerConfig{kTeam, kRobot, 10.5, 1000 * kMs}, health), std::invalid_argument);
  EXPECT_THROW(CommServer(CommServerConfig{kTeam, kRobot, 0.0, 1000 * kMs}, health), std::invalid_argument);
}

TEST_F(CommServerTest, OwnStateCarriesPoseBallAndTheLatestIntent) {
  auto first = server.onWorldModel(world(0));
  ASSERT_TRUE(first.message);
  EXPECT_EQ(first.message->role(), msg::ROLE_NONE) << "no intent yet";
  EXPECT_EQ(first.message->intention(), msg::INTENTION_IDLE);
  EXPECT_DOUBLE_EQ(first.message->target().x(), 1.0) << "target: the own position";

  EXPECT_TRUE(server.onTeamIntent(intent(80 * kMs, msg::ROLE_SUPPORTER, msg::INTENTION_MOVE)).message);
  EXPECT_TRUE(server.onTeamIntent(intent(90 * kMs)).message);
  const auto out = server.onWorldModel(world(100 * kMs, 4.0, 1.5, -0.25));
  ASSERT_TRUE(out.message);
  const msg::TeamMateState& s = *out.message;
  EXPECT_EQ(s.team(), kTeam);
  EXPECT_EQ(s.robot(), kRobot);
  EXPECT_EQ(s.stamp_ns(), 100 * kMs);
  EXPECT_DOUBLE_EQ(s.pose().x(), 4.0);
  EXPECT_DOUBLE_EQ(s.pose().theta(), -0.25);
  EXPECT_TRUE(s.ball().valid());
  EXPECT_DOUBLE_EQ(s.ball().position().x(), 3.0);
  EXPECT_DOUBLE_EQ(s.ball().velocity().x(), -1.0);
  EXPECT_EQ(s.role(), msg::ROLE_ATTACKER);
  EXPECT_EQ(s.intention(), msg::INTENTION_SHOOT);
  EXPECT_DOUBLE_EQ(s.target().x(), 9.0);

  // The intent goes stale after its timeout (message time).
  const auto later = server.onWorldModel(world(1200 * kMs));
  ASSERT_TRUE(later.message);
  EXPECT_EQ(later.message->role(), msg::ROLE_NONE);
  EXPECT_EQ(later.message->intention(), msg::INTENTION_IDLE);
}

TEST_F(CommServerTest, LostBallIsSentWithoutItsOldNumbers) {
  msg::WorldModel m = world(0);
  m.ball().valid(false);
  m.ball().position().x(kNan);  // meaningless while not valid: not a reason to drop
  const auto out = server.onWorldModel(m);
  ASSERT_TRUE(out.message);
  EXPECT_FALSE(out.message->ball().valid());
  EXPECT_DOUBLE_EQ(out.message->ball().position().x(), 0.0);
}

TEST_F(CommServerTest, BadWorldModelsAndIntentsAreDroppedAndCounted) {
  std::vector<msg::WorldModel> bad(6, world(0));
  bad[0].pose().pose().x(kNan);
  bad[1].pose().pose().theta(std::numeric_limits<double>::infinity());
  bad[2].ball().velocity().y(kNan);
  bad[3].robot(kRobot + 1);
  bad[4].team(0);
  bad[5].pose().pose().y(1e6);
  for (const auto& m : bad) {
    const auto out = server.onWorldModel(m);
    EXPECT_FALSE(out.message);
    EXPECT_TRUE(out.rejected);
  }
  msg::TeamIntent bad_intent = intent(0);
  bad_intent.target().y(kNan);
  EXPECT_TRUE(server.onTeamIntent(bad_intent).rejected);
  bad_intent = intent(0);
  bad_intent.role(static_cast<msg::Role>(42));
  EXPECT_TRUE(server.onTeamIntent(bad_intent).rejected);
  EXPECT_EQ(counter(frame::kInvalidMessages), bad.size() + 2);
  // A bad intent changed nothing: the state still has no role.
  const auto out = server.onWorldModel(world(0));
  ASSERT_TRUE(out.message) << "the bad ones did not start the rate limit";
  EXPECT_EQ(out.message->role(), msg::ROLE_NONE);
  // Older than the previous: dropped.
  server.onWorldModel(world(500 * kMs));
  EXPECT_TRUE(server.onWorldModel(world(400 * kMs)).rejected);
  EXPECT_EQ(counter(frame::kDroppedMessages), 1u);
}

TEST_F(CommServerTest, TeamMatesAreForwardedButNotTheOwnEcho) {
  const auto other = server.onTeamMate(mate(1));
  ASSERT_TRUE(other.message);
  EXPECT_EQ(other.message->robot(), 1);
  EXPECT_EQ(other.message->role(), msg::ROLE_DEFENDER);
  const auto echo = server.onTeamMate(mate(kRobot));
  EXPECT_FALSE(echo.message);
  EXPECT_FALSE(echo.rejected) << "the echo is normal, not bad input";
  EXPECT_EQ(counter(frame::kInvalidMessages), 0u);
}

TEST_F(CommServerTest, BadTeamMatesAreDroppedAndCounted) {
  std::vector<msg::TeamMateState> bad(7, mate(2));
  bad[0].pose().x(kNan);
  bad[1].pose().theta(kNan);
  bad[2].team(0);  // the other team on this team's domain
  bad[3].robot(0);
  bad[4].robot(9);
  bad[5].intention(static_cast<msg::Intention>(99));
  bad[6].ball().valid(true);
  bad[6].ball().confidence(1.5);
  for (const auto& m : bad) {
    const auto out = server.onTeamMate(m);
    EXPECT_FALSE(out.message);
    EXPECT_TRUE(out.rejected);
  }
  EXPECT_EQ(counter(frame::kInvalidMessages), bad.size());
}

TEST_F(CommServerTest, RefereeStateIsRelayedUnchangedOrDroppedWhenBad) {
  const auto out = server.onRefereeState(referee());
  ASSERT_TRUE(out.message);
  EXPECT_EQ(*out.message, referee());
  msg::RefereeState bad = referee();
  bad.stage(static_cast<msg::RefereeStage>(10));
  EXPECT_FALSE(server.onRefereeState(bad).message);
  bad = referee();
  bad.set_piece_owner(2);
  EXPECT_FALSE(server.onRefereeState(bad).message);
  bad = referee();
  bad.set_piece(static_cast<msg::RefereeCommand>(200));
  EXPECT_FALSE(server.onRefereeState(bad).message);
  bad = referee();
  bad.command_target_team(msg::NO_TEAM);
  EXPECT_TRUE(server.onRefereeState(bad).message) << "NO_TEAM is a valid target";
  msg::RefereeState late = referee();
  late.last_command(msg::COMMAND_HALF_TIME);
  EXPECT_TRUE(server.onRefereeState(late).message) << "every command of the RefBox 2.x table";
  late.last_command(msg::COMMAND_WELCOME);
  EXPECT_TRUE(server.onRefereeState(late).message);
  bad = referee();
  bad.last_command(static_cast<msg::RefereeCommand>(msg::COMMAND_WELCOME + 1));
  EXPECT_FALSE(server.onRefereeState(bad).message);
  EXPECT_EQ(counter(frame::kInvalidMessages), 4u);
}

TEST_F(CommServerTest, TeamTrafficIsCountedAndItsRateReportedPerSecond) {
  EXPECT_FALSE(server.takeTxRate(0));
  for (int i = 0; i < 10; ++i) server.recordTeamTx(120, i * 100 * kMs);
  EXPECT_FALSE(server.takeTxRate(900 * kMs));
  const auto rate = server.takeTxRate(1000 * kMs);
  ASSERT_TRUE(rate);
  EXPECT_EQ(rate->bytes, 1200u);
  EXPECT_EQ(rate->samples, 10u);
  EXPECT_DOUBLE_EQ(rate->bytes_per_second, 1200.0);
  EXPECT_EQ(counter(kTeamTxBytes), 1200u);
  EXPECT_FALSE(server.takeTxRate(1500 * kMs));
  const auto idle = server.takeTxRate(2000 * kMs);
  ASSERT_TRUE(idle);
  EXPECT_DOUBLE_EQ(idle->bytes_per_second, 0.0);
  EXPECT_EQ(counter(kTeamTxBytes), 1200u);
}

TEST(CommServerSettings, TheExampleConfigLoads) {
  frame::ServiceSpec spec("comm_server", "the team bridge");
  spec.declare_config = declareCommServerKeys;
  const frame::Config c =
      frame::serviceSchema(spec).load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml");
  const CommServerConfig cc =
      readCommServerConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
  EXPECT_DOUBLE_EQ(cc.rate_hz, 10.0);
  EXPECT_EQ(cc.intent_timeout_ns, 1000 * kMs);
  EXPECT_EQ(cc.team, 0);
  EXPECT_EQ(cc.robot, 2);
  EXPECT_THROW(frame::serviceSchema(spec).defaults({{"robot", "1"}, {"comm_server.rate_hz", "20"}}),
               frame::ConfigError);
}

}  // namespace
}  // namespace omni::comm_server

// RefereeBridge: the bytes of the TCP stream in, referee/state samples out; bad input counted
// and never applied; the conversion to msg::RefereeState; the settings and the example config.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "frame/cli.hpp"
#include "frame/health_stats.hpp"
#include "referee_bridge/referee_bridge.hpp"
#include "referee_bridge/referee_bridge_settings.hpp"
#include "referee_bridge/referee_state.hpp"

namespace omni::referee_bridge {
namespace {

using namespace std::string_literals;

std::string frame(const std::string& json) { return json + '\0'; }

std::string pretty(const std::string& command, const std::string& target, int robot = 0) {
  return "{\n  \"robotID\": " + std::to_string(robot) + ",\n  \"command\": \"" + command +
         "\",\n  \"targetTeam\": \"" + target + "\"\n}" + '\0';
}

std::string fields(const msg::RefereeState& s) {
  // No operator== is generated; the fields that matter, printed.
  std::string out = std::to_string(s.stamp_ns()) + "/" + std::to_string(s.stage()) + "/" +
                    std::to_string(s.last_command()) + "/" +
                    std::to_string(s.command_target_team()) + "/" + std::to_string(s.score()[0]) +
                    ":" + std::to_string(s.score()[1]) + "/" + std::to_string(s.set_piece_owner()) +
                    "/" + std::to_string(s.command_counter()) + "/" +
                    std::to_string(s.command_robot()) + "/" + std::to_string(s.connected());
  for (const auto& p : s.penalties()) {
    out += "|" + std::to_string(p.team()) + "," + std::to_string(p.robot()) + "," +
           std::to_string(p.yellow_cards()) + "," + std::to_string(p.red_card()) + "," +
           std::to_string(p.in_repair());
  }
  return out;
}

class BridgeTest : public ::testing::Test {
 protected:
  BridgeSettings settings(int slot, Protocol protocol = Protocol::Json) {
    BridgeSettings s;
    s.protocol = protocol;
    s.team_slot = slot;
    s.team_id = slot == 0 ? "224.16.32.127" : "224.16.32.127:1";
    s.legacy_cyan_slot = 0;
    return s;
  }
  std::uint64_t counter(std::string_view name) const { return health.snapshot(0).counter(name); }
  frame::HealthStats health{"referee_bridge"};
};

TEST_F(BridgeTest, ConnectingPublishesASafeStopAndACommandReplacesIt) {
  RefereeBridge b(settings(0), health);
  EXPECT_FALSE(b.current().connected());
  EXPECT_EQ(b.current().last_command(), msg::COMMAND_STOP);
  BridgeOutput out = b.onConnected(5);
  ASSERT_EQ(out.states.size(), 1u);
  EXPECT_TRUE(out.states[0].connected());
  EXPECT_EQ(out.states[0].last_command(), msg::COMMAND_STOP);
  out = b.onBytes(pretty("KICKOFF", "224.16.32.127"), 6);
  ASSERT_EQ(out.states.size(), 1u);
  EXPECT_EQ(out.states[0].last_command(), msg::COMMAND_KICKOFF);
  EXPECT_EQ(out.states[0].command_target_team(), 0);
  EXPECT_EQ(out.states[0].command_counter(), 1u);
  EXPECT_EQ(out.states[0].stamp_ns(), 6);
  out = b.onDisconnected(9);
  ASSERT_EQ(out.states.size(), 1u);
  EXPECT_FALSE(out.states[0].connected());
  EXPECT_EQ(out.states[0].last_command(), msg::COMMAND_STOP);
}

TEST_F(BridgeTest, OneStatePerCommandOfABurstSplitAtEveryByte) {
  const std::string stream = pretty("STOP", "") + pretty("GOAL", "224.16.32.127:1") +
                             pretty("KICKOFF", "224.16.32.127") + pretty("START", "");
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    RefereeBridge b(settings(1), health);
    b.onConnected(0);
    BridgeOutput first = b.onBytes(std::string_view(stream).substr(0, cut), 1);
    BridgeOutput second = b.onBytes(std::string_view(stream).substr(cut), 2);
    ASSERT_EQ(first.states.size() + second.states.size(), 4u) << cut;
    const msg::RefereeState last = b.current();
    EXPECT_EQ(last.last_command(), msg::COMMAND_START);
    EXPECT_EQ(last.score()[1], 1);  // the ':1' id is this team's (slot 1)
    EXPECT_EQ(last.set_piece_owner(), 0);
    EXPECT_EQ(last.command_counter(), 4u);
  }
}

TEST_F(BridgeTest, EveryCommandOfTheTableThroughTheWholePath) {
  RefereeBridge b(settings(0), health);
  b.onConnected(0);
  std::uint32_t commands = 0;
  for (int i = 0; i < kCommandCount; ++i) {
    const auto command = static_cast<Command>(i);
    // WELCOME confirms the own id; every team command is for the other team.
    const std::string target = command == Command::Welcome ? "224.16.32.127"
                               : isTeamCommand(command)    ? "224.16.32.127:1"
                                                           : "";
    const BridgeOutput out = b.onBytes(pretty(std::string(commandName(command)), target, 7), i);
    if (command == Command::Welcome) {
      EXPECT_TRUE(out.states.empty());
      continue;
    }
    ASSERT_EQ(out.states.size(), 1u) << commandName(command);
    const msg::RefereeState& s = out.states[0];
    EXPECT_EQ(s.last_command(), toMessageCommand(command));
    EXPECT_EQ(s.command_counter(), ++commands);
    EXPECT_EQ(s.command_target_team(), isTeamCommand(command) ? 1 : msg::NO_TEAM)
        << commandName(command);
    EXPECT_EQ(s.command_robot(), namesRobot(command) ? 7 : 0) << commandName(command);
  }
  EXPECT_EQ(commands, static_cast<std::uint32_t>(kCommandCount - 1));
  EXPECT_EQ(counter(frame::kInvalidMessages), 0u);
}

TEST_F(BridgeTest, WelcomeBeforeAndAfterCommands) {
  // Configured as the first connection, welcomed as the second ("...:1"): targets follow.
  BridgeSettings s = settings(0);
  RefereeBridge b(s, health);
  b.onConnected(0);
  b.onBytes(pretty("GOAL", "224.16.32.127"), 1);  // before WELCOME: the configured id
  EXPECT_EQ(b.current().score()[0], 1);
  BridgeOutput out = b.onBytes(frame(R"({"command":"WELCOME","targetTeam":"224.16.32.127:1"})"), 2);
  EXPECT_TRUE(out.states.empty());  // nothing the robots see changed
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_EQ(b.keeper().ownTeamId(), "224.16.32.127:1");
  b.onBytes(pretty("GOAL", "224.16.32.127:1"), 3);
  EXPECT_EQ(b.current().score()[0], 2);
  b.onBytes(pretty("GOAL", "224.16.32.127"), 4);
  EXPECT_EQ(b.current().score()[1], 1);
  EXPECT_EQ(b.current().last_command(), msg::COMMAND_GOAL);
}

TEST_F(BridgeTest, BadInputIsCountedAndNeverChangesTheState) {
  RefereeBridge b(settings(0), health);
  b.onConnected(0);
  b.onBytes(pretty("FREEKICK", "224.16.32.127:1"), 1);
  const std::string before = fields(b.current());
  const std::string bad = frame(R"({"command":"STOP")") +      // malformed
                          frame(R"({"command":"KICKOFF"})") +  // no team: malformed
                          frame(R"({"command":"DANCE"})") +    // unknown
                          "\x01\x02\xff"s + '\0' +             // junk
                          std::string(100'001, 'x') + '\0' +   // oversize
                          frame(R"({"command":""})");          // empty: ignored
  BridgeOutput out = b.onBytes(bad, 2);
  EXPECT_TRUE(out.states.empty());
  EXPECT_EQ(out.problems.size(), 5u);
  EXPECT_EQ(fields(b.current()), before);
  EXPECT_EQ(counter(kMalformedCounter), 2u);
  EXPECT_EQ(counter(kUnknownCounter), 1u);
  EXPECT_EQ(counter(kJunkCounter), 1u);
  EXPECT_EQ(counter(kOversizeCounter), 1u);
  EXPECT_EQ(counter(kIgnoredCounter), 1u);
  EXPECT_EQ(counter(frame::kInvalidMessages), 5u);
  EXPECT_EQ(counter(kCommandsCounter), 1u);
  // The stream is still in step: the next command is read.
  out = b.onBytes(pretty("START", ""), 3);
  ASSERT_EQ(out.states.size(), 1u);
  EXPECT_EQ(out.states[0].last_command(), msg::COMMAND_START);
}

TEST_F(BridgeTest, AReconnectDropsAHalfMessageAndIsCounted) {
  RefereeBridge b(settings(0), health);
  b.onConnected(0);
  b.onBytes("{\"command\":\"GO", 1);
  b.onDisconnected(2);
  b.onConnected(3);
  BridgeOutput out = b.onBytes(frame(R"({"command":"START"})"), 4);
  ASSERT_EQ(out.states.size(), 1u);
  EXPECT_EQ(counter(frame::kInvalidMessages), 0u);
  EXPECT_EQ(counter(kReconnectsCounter), 1u);
}

TEST_F(BridgeTest, ResetClearsTheGame) {
  RefereeBridge b(settings(0), health);
  b.onConnected(0);
  b.onBytes(pretty("FIRST_HALF", "") + pretty("GOAL", "224.16.32.127") +
                pretty("YELLOW_CARD", "224.16.32.127", 2) + pretty("RESET", ""),
            1);
  const msg::RefereeState s = b.current();
  EXPECT_EQ(s.last_command(), msg::COMMAND_RESET);
  EXPECT_EQ(s.stage(), msg::STAGE_PRE_GAME);
  EXPECT_EQ(s.score()[0], 0);
  EXPECT_TRUE(s.penalties().empty());
  EXPECT_EQ(s.command_counter(), 4u);
}

TEST_F(BridgeTest, LegacyProtocolEchoesTheStarAndMapsColours) {
  BridgeSettings s = settings(1, Protocol::Legacy);
  s.legacy_cyan_slot = 1;
  RefereeBridge b(s, health);
  b.onConnected(0);
  BridgeOutput out = b.onBytes("*Ak*x", 1);
  EXPECT_EQ(out.reply, "**");
  ASSERT_EQ(out.states.size(), 2u);
  EXPECT_EQ(out.states[0].score()[1], 1);  // 'A': goal for cyan = slot 1
  EXPECT_EQ(out.states[1].last_command(), msg::COMMAND_KICKOFF);
  EXPECT_EQ(out.states[1].command_target_team(), 0);  // 'k': magenta = slot 0
  EXPECT_EQ(counter(kUnknownCounter), 1u);
  EXPECT_EQ(counter(frame::kInvalidMessages), 1u);
}

TEST(RefereeState, EveryFieldAndTheCommandAndStageTables) {
  GameState g;
  g.stamp_ns = 123;
  g.stage = Stage::OvertimeHalfTime;
  g.last_command = Command::DoubleYellow;
  g.command_target_team = 1;
  g.score = {3, 4};
  g.set_piece_owner = 0;
  g.set_piece = Command::Corner;
  g.command_counter = 77;
  g.command_robot = 9;
  g.connected = true;
  g.penalties.push_back(RobotPenalty{1, 9, 2, true, true});
  const msg::RefereeState m = toRefereeState(g);
  EXPECT_EQ(m.stamp_ns(), 123);
  EXPECT_EQ(m.stage(), msg::STAGE_OVERTIME_HALF_TIME);
  EXPECT_EQ(m.last_command(), msg::COMMAND_DOUBLE_YELLOW);
  EXPECT_EQ(m.command_target_team(), 1);
  EXPECT_EQ(m.score()[0], 3);
  EXPECT_EQ(m.score()[1], 4);
  EXPECT_EQ(m.set_piece_owner(), 0);
  EXPECT_EQ(m.set_piece(), msg::COMMAND_CORNER);
  EXPECT_EQ(toRefereeState(GameState{}).set_piece(), msg::COMMAND_NONE);
  EXPECT_EQ(m.command_counter(), 77u);
  EXPECT_EQ(m.command_robot(), 9);
  EXPECT_TRUE(m.connected());
  ASSERT_EQ(m.penalties().size(), 1u);
  EXPECT_EQ(m.penalties()[0].team(), 1);
  EXPECT_EQ(m.penalties()[0].robot(), 9);
  EXPECT_EQ(m.penalties()[0].yellow_cards(), 2);
  EXPECT_TRUE(m.penalties()[0].red_card());
  EXPECT_TRUE(m.penalties()[0].in_repair());
  EXPECT_EQ(msg::NO_TEAM, kNoTeam);

  // Every command and stage has its own IDL value.
  std::set<int> commands, stages;
  for (int i = 0; i < kCommandCount; ++i) {
    commands.insert(static_cast<int>(toMessageCommand(static_cast<Command>(i))));
  }
  EXPECT_EQ(commands.size(), static_cast<std::size_t>(kCommandCount));
  EXPECT_EQ(commands.count(msg::COMMAND_NONE), 0u);
  for (int i = 0; i <= static_cast<int>(Stage::PostGame); ++i) {
    stages.insert(static_cast<int>(toMessageStage(static_cast<Stage>(i))));
  }
  EXPECT_EQ(stages.size(), static_cast<std::size_t>(msg::STAGE_POST_GAME) + 1);
  EXPECT_EQ(toMessageCommand(Command::GameOver), msg::COMMAND_GAME_OVER);
  EXPECT_EQ(toMessageCommand(Command::Subgoal), msg::COMMAND_SUBGOAL);
  EXPECT_EQ(toMessageCommand(Command::IsAlive), msg::COMMAND_IS_ALIVE);
}

frame::ServiceSpec bridgeSpec() {
  frame::ServiceSpec spec("referee_bridge", "referee box client", frame::ServiceScope::Team);
  spec.declare_config = declareRefereeBridgeKeys;
  return spec;
}

TEST(Settings, DefaultsAndTheTeamIdBySlot) {
  const frame::ConfigSchema schema = frame::serviceSchema(bridgeSpec());
  for (const int slot : {0, 1}) {
    const frame::Config c = schema.defaults({{"team.slot", std::to_string(slot)}});
    const RefereeBridgeConfig r =
        readRefereeBridgeConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Team), "");
    EXPECT_EQ(r.refbox.host, "127.0.0.1");
    EXPECT_EQ(r.refbox.port, 28097);
    EXPECT_EQ(r.bridge.protocol, Protocol::Json);
    EXPECT_EQ(r.bridge.team_slot, slot);
    EXPECT_EQ(r.bridge.team_id, slot == 0 ? "224.16.32.127" : "224.16.32.127:1");
    EXPECT_DOUBLE_EQ(r.worldstate_hz, 10.0);
    EXPECT_EQ(r.reconnect_initial_ns, 200'000'000);
    EXPECT_EQ(r.reconnect_max_ns, 5'000'000'000);
  }
}

TEST(Settings, KeysAndTheRefboxFlag) {
  const frame::ConfigSchema schema = frame::serviceSchema(bridgeSpec());
  const frame::Config c = schema.defaults({{"referee_bridge.protocol", "legacy"},
                                           {"referee_bridge.team_id", "224.16.32.40"},
                                           {"referee_bridge.legacy_cyan_slot", "1"},
                                           {"referee_bridge.refbox", "refbox.local:1234"}});
  const frame::FrameSettings f = frame::readFrameSettings(c, frame::ServiceScope::Team);
  RefereeBridgeConfig r = readRefereeBridgeConfig(c, f, "");
  EXPECT_EQ(r.bridge.protocol, Protocol::Legacy);
  EXPECT_EQ(r.bridge.team_id, "224.16.32.40");
  EXPECT_EQ(r.bridge.legacy_cyan_slot, 1);
  EXPECT_EQ(r.refbox.text(), "refbox.local:1234");
  r = readRefereeBridgeConfig(c, f, "[::1]:28097");
  EXPECT_EQ(r.refbox.host, "::1");
  EXPECT_EQ(r.refbox.text(), "[::1]:28097");
}

TEST(Settings, ABadEndpointIsAConfigError) {
  const frame::ConfigSchema schema = frame::serviceSchema(bridgeSpec());
  const frame::Config c = schema.defaults({{"referee_bridge.refbox", "localhost"}});
  const frame::FrameSettings f = frame::readFrameSettings(c, frame::ServiceScope::Team);
  EXPECT_THROW(readRefereeBridgeConfig(c, f, ""), frame::ConfigError);
  for (const char* bad : {"host:0", "host:65536", ":80", "host:", "::1:80", "[::1]80", "h:8x"}) {
    EXPECT_THROW(readRefereeBridgeConfig(schema.defaults(), f, bad), frame::ConfigError) << bad;
  }
  const frame::Config inverted = schema.defaults({{"referee_bridge.reconnect_initial_ms", "3000"},
                                                  {"referee_bridge.reconnect_max_ms", "1000"}});
  EXPECT_THROW(readRefereeBridgeConfig(inverted, f, ""), frame::ConfigError);
}

TEST(Settings, TheExampleConfigHasTheBridgesSection) {
  const frame::Config c = frame::serviceSchema(bridgeSpec())
                              .load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml");
  const RefereeBridgeConfig r =
      readRefereeBridgeConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Team), "");
  EXPECT_EQ(r.refbox.text(), "127.0.0.1:28097");
  EXPECT_EQ(r.bridge.protocol, Protocol::Json);
  EXPECT_NE(c.origin("referee_bridge.protocol"), "default");  // the file sets it
}

}  // namespace
}  // namespace omni::referee_bridge

// The real referee_bridge (services/referee_bridge) against omni-refbox over real TCP, with
// referee/state read on the team domain of the test's own block of domain ids:
// - WELCOME sets the bridge's id: a team-1 bridge alone is welcomed as 224.16.32.127, so a
//   KICKOFF for that id is its own (slot 1), not the other team's as its configured id says;
// - two bridges get "224.16.32.127" and "224.16.32.127:1" and agree on whom each command is
//   for; their worldstate passes the box's check;
// - the arbiter's call (arbiter/call, field domain) through omni-refbox --auto reaches the
//   bridge's referee/state;
// - issue #6 test (d): omni-refbox killed and restarted, the bridge reconnects, referee/state
//   says STOP (connected) until the next command, which then arrives.

#include <gtest/gtest.h>
#include <signal.h>

#include <regex>
#include <string>

#include "dds/participant.hpp"
#include "dds/typed.hpp"
#include "msg/matchPubSubTypes.h"
#include "refbox_harness.hpp"

namespace omni::test {
namespace {

bool isCommand(const msg::RefereeState& s, msg::RefereeCommand command, bool connected = true) {
  return s.last_command() == command && s.connected() == connected;
}

TEST(RefboxBridge, WelcomeSetsTheBridgesIdAndACommandReachesRefereeState) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefereeWatch watch(slot, 1);
  RefboxProcess box(slot, port, {"--welcome-delay-ms", "100"});
  BridgeProcess bridge(slot, 1, port);
  ASSERT_TRUE(watch.waitFor([](const msg::RefereeState& s) { return s.connected(); }))
      << bridge.err();
  ASSERT_TRUE(box.waitWelcomed(1)) << box.out();
  box.command("KICKOFF A");
  const auto kickoff = watch.waitFor(
      [](const msg::RefereeState& s) { return s.last_command() == msg::COMMAND_KICKOFF; });
  ASSERT_TRUE(kickoff) << bridge.err();
  const msg::RefereeState state = watch.samples()[*kickoff];
  EXPECT_EQ(state.command_target_team(), 1);  // its own: WELCOME named it 224.16.32.127
  EXPECT_EQ(state.set_piece_owner(), 1);
  EXPECT_TRUE(state.connected());
  box.command("GOAL A");
  const auto goal = watch.waitFor(
      [](const msg::RefereeState& s) { return s.last_command() == msg::COMMAND_GOAL; }, *kickoff);
  ASSERT_TRUE(goal);
  EXPECT_EQ(watch.samples()[*goal].score()[1], 1);
  EXPECT_EQ(watch.samples()[*goal].score()[0], 0);
  EXPECT_TRUE(exitedWith(bridge.stop(), 0));
  EXPECT_TRUE(exitedWith(box.stop(), 0));
}

TEST(RefboxBridge, TwoBridgesArePlainAndColonOneAndAgreeOnTargets) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefereeWatch team0(slot, 0);
  RefereeWatch team1(slot, 1);
  RefboxProcess box(slot, port, {"--welcome-delay-ms", "100"});
  BridgeProcess bridge0(slot, 0, port);
  // Team 0 connects first, so it is side A (the match launcher does the same).
  ASSERT_TRUE(team0.waitFor([](const msg::RefereeState& s) { return s.connected(); }))
      << bridge0.err();
  BridgeProcess bridge1(slot, 1, port);
  ASSERT_TRUE(team1.waitFor([](const msg::RefereeState& s) { return s.connected(); }))
      << bridge1.err();
  ASSERT_TRUE(box.waitWelcomed(2)) << box.out();
  const std::string status = box.out().substr(box.out().rfind("side A:"));
  EXPECT_NE(status.find("side A: 224.16.32.127 ("), std::string::npos) << status;
  EXPECT_NE(status.find("side B: 224.16.32.127:1 ("), std::string::npos) << status;

  box.command("KICKOFF A");
  for (RefereeWatch* w : {&team0, &team1}) {
    const auto i = w->waitFor(
        [](const msg::RefereeState& s) { return s.last_command() == msg::COMMAND_KICKOFF; });
    ASSERT_TRUE(i);
    EXPECT_EQ(w->samples()[*i].command_target_team(), 0);
  }
  box.command("FREEKICK B");
  for (RefereeWatch* w : {&team0, &team1}) {
    const auto i = w->waitFor(
        [](const msg::RefereeState& s) { return s.last_command() == msg::COMMAND_FREEKICK; });
    ASSERT_TRUE(i);
    EXPECT_EQ(w->samples()[*i].command_target_team(), 1);
  }
  // Both bridges' worldstate (10 Hz) passes the box's check.
  ASSERT_TRUE(box.waitForStatus([](const std::string& s) {
    const std::regex valid(R"(team 224\.16\.32\.127(:1)?: worldstate [1-9]\d* valid)");
    const auto begin = std::sregex_iterator(s.begin(), s.end(), valid);
    return std::distance(begin, std::sregex_iterator()) == 2;
  })) << box.out();
  EXPECT_TRUE(exitedWith(bridge1.stop(), 0));
  EXPECT_TRUE(exitedWith(bridge0.stop(), 0));
  EXPECT_TRUE(exitedWith(box.stop(), 0));
  const nlohmann::json stats = box.stats();
  EXPECT_EQ(stats["teams"]["224.16.32.127"]["connections"], 1);
  EXPECT_EQ(stats["teams"]["224.16.32.127:1"]["connections"], 1);
  EXPECT_EQ(stats["teams"]["224.16.32.127"]["worldstate_invalid"], 0);
  EXPECT_EQ(stats["teams"]["224.16.32.127:1"]["worldstate_invalid"], 0);
}

TEST(RefboxBridge, KilledAndRestartedBoxTheBridgeReconnectsAndHoldsStopUntilTheNextCommand) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefereeWatch watch(slot, 0);
  auto box = std::make_unique<RefboxProcess>(slot, port,
                                             std::vector<std::string>{"--welcome-delay-ms", "100"});
  BridgeProcess bridge(slot, 0, port);
  ASSERT_TRUE(box->waitWelcomed(1)) << box->out();
  box->command("KICKOFF A");
  box->command("START");
  const auto started =
      watch.waitFor([](const msg::RefereeState& s) { return isCommand(s, msg::COMMAND_START); });
  ASSERT_TRUE(started) << bridge.err();

  box->kill();
  const auto lost = watch.waitFor(
      [](const msg::RefereeState& s) { return isCommand(s, msg::COMMAND_STOP, false); }, *started);
  ASSERT_TRUE(lost) << bridge.err();

  box = std::make_unique<RefboxProcess>(slot, port,
                                        std::vector<std::string>{"--welcome-delay-ms", "100"});
  const auto reconnected =
      watch.waitFor([](const msg::RefereeState& s) { return s.connected(); }, *lost);
  ASSERT_TRUE(reconnected) << bridge.err();
  EXPECT_EQ(watch.samples()[*reconnected].last_command(), msg::COMMAND_STOP);
  ASSERT_TRUE(box->waitWelcomed(1)) << box->out();

  box->command("FREEKICK A");
  const auto next = watch.waitFor(
      [](const msg::RefereeState& s) { return s.last_command() == msg::COMMAND_FREEKICK; },
      *reconnected);
  ASSERT_TRUE(next) << bridge.err();
  const std::vector<msg::RefereeState> samples = watch.samples();
  // From the loss of the box to the next command the robots are told STOP, nothing else.
  for (std::size_t i = *lost; i < *next; ++i) {
    EXPECT_EQ(samples[i].last_command(), msg::COMMAND_STOP) << "sample " << i;
  }
  EXPECT_TRUE(samples[*next].connected());
  EXPECT_EQ(samples[*next].command_target_team(), 0);
  EXPECT_GT(samples[*next].command_counter(), samples[*started].command_counter());
  EXPECT_TRUE(exitedWith(bridge.stop(), 0));
  EXPECT_TRUE(exitedWith(box->stop(), 0));
}

TEST(RefboxBridge, AnArbiterCallReachesRefereeStateThroughAuto) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefereeWatch watch(slot, 0);
  dds::Participant field(dds::fieldDomain(slot.offset()), {.name = "refbox_test_arbiter"});
  dds::Writer<msg::ArbiterCall, msg::ArbiterCallPubSubType> calls(field, dds::TopicId::ArbiterCall);
  msg::ArbiterCall kickoff;
  kickoff.seq(1);
  kickoff.command(msg::COMMAND_KICKOFF);
  kickoff.target_team(0);
  calls.write(kickoff);  // waits in the box until the bridge is welcomed (--wait-teams 1)
  RefboxProcess box(slot, port, {"--auto", "--wait-teams", "1", "--welcome-delay-ms", "100"});
  BridgeProcess bridge(slot, 0, port);
  const auto i =
      watch.waitFor([](const msg::RefereeState& s) { return isCommand(s, msg::COMMAND_KICKOFF); });
  ASSERT_TRUE(i) << bridge.err() << box.err();
  EXPECT_EQ(watch.samples()[*i].command_target_team(), 0);
  msg::ArbiterCall goal;
  goal.seq(2);
  goal.command(msg::COMMAND_GOAL);
  goal.target_team(1);  // side B never had a team: "224.16.32.0", the other team for the bridge
  calls.write(goal);
  const auto j =
      watch.waitFor([](const msg::RefereeState& s) { return isCommand(s, msg::COMMAND_GOAL); }, *i);
  ASSERT_TRUE(j) << box.err();
  EXPECT_EQ(watch.samples()[*j].score()[1], 1);
  EXPECT_TRUE(exitedWith(bridge.stop(), 0));
  EXPECT_TRUE(exitedWith(box.stop(), 0));
  EXPECT_EQ(box.stats()["arbiter_calls"]["sent"], 2);
}

}  // namespace
}  // namespace omni::test

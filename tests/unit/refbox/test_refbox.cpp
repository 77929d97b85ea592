// The box towards the base stations, without sockets: identity from the address (LOCALHOST
// twice gives "…" and "…:1"), the private WELCOME after the accept delay, rejections with a
// RESET to everyone, broadcasts to every open connection (before WELCOME too), cards held back
// and sent in one write with the next state change, bursts, RESET closing everything,
// worldstate counted per team, refused requests changing nothing.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "message_format.hpp"
#include "refbox.hpp"

namespace omni::refbox {
namespace {

using namespace std::string_literals;

constexpr Millis kDelay(500);

TeamTable table() { return TeamTable::load(OMNI_REFBOX_TEAMS_FILE); }

RefBox box() { return RefBox(table(), RefBoxOptions{kDelay}); }

std::string msgOf(const std::string& command, const std::string& target, int robot = 0) {
  return formatMessage({command, target, robot});
}

std::vector<ConnectionId> recipients(const Actions& a) {
  std::vector<ConnectionId> out;
  for (const Write& w : a.writes) {
    out.push_back(w.to);
  }
  return out;
}

CommandRequest request(const std::string& command, TargetRef target = TargetRef::none(),
                       std::vector<int> robots = {}) {
  return {command, std::move(target), std::move(robots)};
}

const std::string kWorldstate =
    R"({"type":"worldstate","teamName":"t","intention":"","ageMs":1,"robots":[],"balls":[],"obstacles":[]})";

TEST(RefBox, LocalhostTwiceGetsThePlainIdAndColonOne) {
  RefBox b = box();
  EXPECT_TRUE(b.onConnect(1, "127.0.0.1", Millis(0)).writes.empty());
  EXPECT_TRUE(b.onConnect(2, "127.0.0.1", Millis(100)).writes.empty());
  EXPECT_EQ(b.sideId(0), "224.16.32.127");
  EXPECT_EQ(b.sideId(1), "224.16.32.127:1");
  EXPECT_EQ(b.openConnections(), 2);
  EXPECT_EQ(b.welcomedTeams(), 0);
}

TEST(RefBox, WelcomeIsPrivateAndComesAfterTheDelay) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.5", Millis(100));
  EXPECT_EQ(b.nextDeadline(), Millis(500));
  EXPECT_TRUE(b.poll(Millis(499)).writes.empty());
  const Actions first = b.poll(Millis(500));
  ASSERT_EQ(first.writes.size(), 1U);
  EXPECT_EQ(first.writes[0].to, 1U);
  EXPECT_EQ(first.writes[0].bytes, msgOf("WELCOME", "224.16.32.127"));
  EXPECT_EQ(b.nextDeadline(), Millis(600));
  const Actions second = b.poll(Millis(700));
  ASSERT_EQ(second.writes.size(), 1U);
  EXPECT_EQ(second.writes[0].to, 2U);
  EXPECT_EQ(second.writes[0].bytes, msgOf("WELCOME", "224.16.32.127:1"));
  EXPECT_TRUE(b.poll(Millis(10000)).writes.empty());
  EXPECT_FALSE(b.nextDeadline());
  EXPECT_EQ(b.welcomedTeams(), 2);
}

TEST(RefBox, WithoutWelcomeDelayNoWelcomeEver) {
  RefBox b(table(), RefBoxOptions{std::nullopt});
  b.onConnect(1, "127.0.0.1", Millis(0));
  EXPECT_FALSE(b.nextDeadline());
  EXPECT_TRUE(b.poll(Millis(1000000)).writes.empty());
  EXPECT_EQ(b.welcomedTeams(), 0);
}

TEST(RefBox, DifferentTeamsKeepTheirPlainIds) {
  RefBox b = box();
  b.onConnect(1, "172.16.37.2", Millis(0));
  b.onConnect(2, "172.16.74.9", Millis(0));
  EXPECT_EQ(b.sideId(0), "224.16.32.37");
  EXPECT_EQ(b.sideId(1), "224.16.32.74");
}

TEST(RefBox, AThirdClientIsRejectedWithAResetToEveryone) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.1", Millis(0));
  const Actions a = b.onConnect(3, "127.0.0.1", Millis(0));
  EXPECT_EQ(recipients(a), (std::vector<ConnectionId>{1, 2, 3}));
  for (const Write& w : a.writes) {
    EXPECT_EQ(w.bytes, msgOf("RESET", ""));
  }
  EXPECT_EQ(a.close, std::vector<ConnectionId>{3});
  EXPECT_EQ(b.openConnections(), 2);
  EXPECT_EQ(b.stats()["connections_rejected"], 1);
  // The rejected one never gets a WELCOME or data counted.
  EXPECT_TRUE(b.onData(3, kWorldstate + '\0').notes.empty());
  EXPECT_EQ(recipients(b.poll(Millis(1000))), (std::vector<ConnectionId>{1, 2}));
}

TEST(RefBox, AnUnknownSubnetIsRejected) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  const Actions a = b.onConnect(2, "10.9.8.7", Millis(0));
  EXPECT_EQ(recipients(a), (std::vector<ConnectionId>{1, 2}));
  EXPECT_EQ(a.close, std::vector<ConnectionId>{2});
  EXPECT_FALSE(b.sideId(1));
}

TEST(RefBox, AFreedSideIsTakenAgainWithTheRightId) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.1", Millis(0));
  b.onClosed(1);
  EXPECT_FALSE(b.sideId(0));
  b.onConnect(3, "127.0.0.1", Millis(0));
  EXPECT_EQ(b.sideId(0), "224.16.32.127");  // the other side holds ":1"
  b.onClosed(2);
  b.onConnect(4, "127.0.0.1", Millis(0));
  EXPECT_EQ(b.sideId(1), "224.16.32.127:1");
  EXPECT_TRUE(b.onClosed(99).notes.empty());  // unknown ids are ignored
}

TEST(RefBox, CommandsAreBroadcastToEveryOpenConnectionBeforeWelcomeToo) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.1", Millis(0));
  const RefBox::SendResult r = b.send(request("KICKOFF", TargetRef::onSide(1)));
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(recipients(r.actions), (std::vector<ConnectionId>{1, 2}));
  for (const Write& w : r.actions.writes) {
    EXPECT_EQ(w.bytes, msgOf("KICKOFF", "224.16.32.127:1"));
  }
  EXPECT_TRUE(r.actions.close.empty());
  const RefBox::SendResult stop = b.send(request("STOP", TargetRef::onSide(0)));
  ASSERT_TRUE(stop.error.empty());
  EXPECT_EQ(stop.actions.writes[0].bytes, msgOf("STOP", ""));  // no target on STOP
  const RefBox::SendResult literal = b.send(request("GOAL", TargetRef::literal("224.16.32.9")));
  EXPECT_EQ(literal.actions.writes[0].bytes, msgOf("GOAL", "224.16.32.9"));
}

TEST(RefBox, CardsAreHeldAndGoInOneWriteWithTheNextStateChange) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  RefBox::SendResult card = b.send(request("YELLOW_CARD", TargetRef::onSide(0), {2}));
  EXPECT_TRUE(card.error.empty());
  EXPECT_TRUE(card.held);
  EXPECT_TRUE(card.actions.writes.empty());
  EXPECT_TRUE(b.send(request("REPAIR", TargetRef::onSide(0), {4, 5})).held);
  const RefBox::SendResult freekick = b.send(request("FREEKICK", TargetRef::onSide(0)));
  ASSERT_EQ(freekick.actions.writes.size(), 1U);
  EXPECT_EQ(freekick.actions.writes[0].bytes, msgOf("FREEKICK", "224.16.32.127"));
  EXPECT_EQ(b.holdBack().held().size(), 3U);
  const RefBox::SendResult start = b.send(request("START"));
  ASSERT_EQ(start.actions.writes.size(), 1U);
  EXPECT_EQ(start.actions.writes[0].bytes,
            msgOf("YELLOW_CARD", "224.16.32.127", 2) + msgOf("REPAIR", "224.16.32.127", 4) +
                msgOf("REPAIR", "224.16.32.127", 5) + msgOf("START", ""));
  EXPECT_TRUE(b.holdBack().held().empty());
  EXPECT_EQ(b.stats()["commands_broadcast"], 5);
}

TEST(RefBox, SubstitutionsOfSeveralRobotsAreOneBurst) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  const RefBox::SendResult r = b.send(request("IS_ALIVE", TargetRef::onSide(0), {1, 2, 3}));
  ASSERT_EQ(r.actions.writes.size(), 1U);
  EXPECT_EQ(r.actions.writes[0].bytes, msgOf("IS_ALIVE", "224.16.32.127", 1) +
                                           msgOf("IS_ALIVE", "224.16.32.127", 2) +
                                           msgOf("IS_ALIVE", "224.16.32.127", 3));
}

TEST(RefBox, ResetIsBroadcastThenEverythingClosesAndIsForgotten) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.1", Millis(0));
  b.send(request("RED_CARD", TargetRef::onSide(1)));
  const RefBox::SendResult r = b.send(request("RESET"));
  EXPECT_EQ(recipients(r.actions), (std::vector<ConnectionId>{1, 2}));
  EXPECT_EQ(r.actions.writes[0].bytes, msgOf("RESET", ""));  // the held card is discarded
  EXPECT_EQ(r.actions.close, (std::vector<ConnectionId>{1, 2}));
  EXPECT_EQ(b.openConnections(), 0);
  const RefBox::SendResult after = b.send(request("KICKOFF", TargetRef::onSide(0)));
  EXPECT_TRUE(after.error.empty());
  EXPECT_TRUE(after.actions.writes.empty());  // no one is connected
  b.onClosed(1);  // the server's close report afterwards changes nothing
  b.onConnect(3, "127.0.0.1", Millis(0));
  EXPECT_EQ(b.sideId(0), "224.16.32.127");
}

TEST(RefBox, ASideThatLeftIsAddressedByItsLastId) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.1", Millis(0));
  b.onClosed(2);
  const RefBox::SendResult r = b.send(request("CORNER", TargetRef::onSide(1)));
  ASSERT_TRUE(r.error.empty());
  EXPECT_EQ(recipients(r.actions), std::vector<ConnectionId>{1});
  EXPECT_EQ(r.actions.writes[0].bytes, msgOf("CORNER", "224.16.32.127:1"));
}

TEST(RefBox, ASideThatNeverHadATeamIsAddressedAsTheRealBoxDoes) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  const RefBox::SendResult r = b.send(request("GOAL", TargetRef::onSide(1)));
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.actions.writes[0].bytes, msgOf("GOAL", "224.16.32.0"));
}

TEST(RefBox, RefusedRequestsSendNothing) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  for (const CommandRequest& bad :
       {request("FOO"), request("WELCOME", TargetRef::onSide(0)), request("KICKOFF"),
        request("KICKOFF", TargetRef::onSide(2)), request("SUBSTITUTION", TargetRef::onSide(0)),
        request("SUBSTITUTION", TargetRef::onSide(0), {0}),
        request("IS_ALIVE", TargetRef::onSide(0), {100}),
        request("GOAL", TargetRef::onSide(0), {3}),
        request("YELLOW_CARD", TargetRef::onSide(0), {-1})}) {
    const RefBox::SendResult r = b.send(bad);
    EXPECT_FALSE(r.error.empty()) << bad.command;
    EXPECT_TRUE(r.actions.writes.empty()) << bad.command;
  }
  EXPECT_TRUE(b.holdBack().held().empty());
  EXPECT_EQ(b.stats()["commands_broadcast"], 0);
}

TEST(RefBox, RawTextIsBroadcastWithANul) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  const Actions a = b.sendRaw("{\"command\":\"FOO\"}");
  ASSERT_EQ(a.writes.size(), 1U);
  EXPECT_EQ(a.writes[0].bytes, "{\"command\":\"FOO\"}\0"s);
}

TEST(RefBox, WorldstatesAreCountedPerTeam) {
  RefBox b = box();
  b.onConnect(1, "127.0.0.1", Millis(0));
  b.onConnect(2, "127.0.0.1", Millis(0));
  const Actions a = b.onData(1, kWorldstate + '\0' + kWorldstate.substr(0, 10));
  EXPECT_EQ(a.worldstates_valid, 1);
  const Actions c = b.onData(1, kWorldstate.substr(10) + '\0' + "\x01\xff junk" + '\0');
  EXPECT_EQ(c.worldstates_valid, 1);
  EXPECT_EQ(c.worldstates_invalid, 1);
  ASSERT_EQ(c.notes.size(), 1U);
  EXPECT_EQ(c.notes[0].level, Note::Level::BadInput);
  b.onData(2, std::string(150000, '{'));
  b.onData(2, "}"s + '\0' + kWorldstate + '\0');
  b.poll(Millis(600));
  b.send(request("STOP"));
  const nlohmann::json stats = b.stats();
  const nlohmann::json& first = stats["teams"]["224.16.32.127"];
  EXPECT_EQ(first["worldstate_valid"], 2);
  EXPECT_EQ(first["worldstate_invalid"], 1);
  EXPECT_EQ(first["connections"], 1);
  EXPECT_EQ(first["commands_sent"], 2);  // WELCOME + STOP
  EXPECT_EQ(first["team"], "localhost");
  const nlohmann::json& second = stats["teams"]["224.16.32.127:1"];
  EXPECT_EQ(second["worldstate_valid"], 1);
  EXPECT_EQ(second["worldstate_invalid"], 1);
  EXPECT_EQ(stats["commands_broadcast"], 1);
  EXPECT_NE(b.statusText().find("224.16.32.127:1"), std::string::npos);
}

}  // namespace
}  // namespace omni::refbox

// omni-refbox over real TCP with raw clients (base stations without a bridge): the private
// WELCOME ids of two LOCALHOST clients, pretty-printed broadcasts in script order, cards held
// back until the next state change, bursts, a third client rejected with RESET, RESET closing
// every socket, junk and overlong worldstate survived and counted, the person at the terminal,
// the arbiter's calls (--auto) sent once each, the statistics at SIGTERM, usage errors.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "dds/participant.hpp"
#include "dds/typed.hpp"
#include "msg/matchPubSubTypes.h"
#include "refbox_harness.hpp"

namespace omni::test {
namespace {

using namespace std::string_literals;

const std::string kPlain = "224.16.32.127";
const std::string kColonOne = "224.16.32.127:1";

const std::string kWorldstate =
    R"({"type":"worldstate","teamName":"raw","intention":"test","ageMs":5,)"
    R"("robots":[{"id":1,"pose":[0,0,0]}],"balls":[],"obstacles":[]})";

std::string writeScript(const std::string& text) {
  static int counter = 0;
  const std::string path = ::testing::TempDir() + "omni_refbox_script_" +
                           std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".txt";
  std::ofstream(path) << text;
  return path;
}

TEST(RefboxTcp, HelpAndUsageErrors) {
  const std::string out =
      ::testing::TempDir() + "omni_refbox_help_" + std::to_string(::getpid()) + ".txt";
  ChildProcess help("/bin/sh", {"-c", "exec '" OMNI_REFBOX_BIN "' --help >'" + out + "'"});
  EXPECT_TRUE(exitedWith(help.wait(kGuard), 0));
  const std::string text = readFile(out);
  for (const char* option : {"--port", "--script", "--stdin", "--auto", "--welcome-delay-ms",
                             "--stats-json", "--wait-teams"}) {
    EXPECT_NE(text.find(option), std::string::npos) << option;
  }
  ChildProcess bad_option(OMNI_REFBOX_BIN, {"--no-such-option"});
  EXPECT_FALSE(exitedWith(bad_option.wait(kGuard), 0));
  const std::string script = writeScript("1 KICKOFF\n");
  ChildProcess bad_script(OMNI_REFBOX_BIN, {"--script", script, "--port", "0"});
  EXPECT_TRUE(exitedWith(bad_script.wait(kGuard), 2));
  ChildProcess bad_teams(OMNI_REFBOX_BIN, {"--teams", "/nonexistent.json", "--port", "0"});
  EXPECT_TRUE(exitedWith(bad_teams.wait(kGuard), 2));
  std::remove(out.c_str());
  std::remove(script.c_str());
}

TEST(RefboxTcp, ScriptReachesTwoLocalhostClientsAsTheRealBoxWritesIt) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  const std::string script = writeScript(
      "# after both WELCOMEs\n"
      "0 KICKOFF A\n"
      "0 YELLOW_CARD B 3\n"
      "0.1 FIRST_HALF\n"
      "0.2 SUBSTITUTION A 4 5\n"
      "0.3 EMPTY B\n"
      "0.3 STOP\n");
  RefboxProcess box(slot, port,
                    {"--script", script, "--wait-teams", "2", "--welcome-delay-ms", "200"}, false);
  RawClient a(port);
  ASSERT_TRUE(a.connected()) << box.err();
  // A's worldstates (valid, junk, an overlong one, valid) are in A's socket before B connects.
  a.send(kWorldstate + '\0' + "\x01\x02\xff not json" + '\0' + std::string(120000, '{') + '\0' +
         kWorldstate + '\0');
  RawClient b(port);
  ASSERT_TRUE(b.connected());
  EXPECT_EQ(a.next(), boxMessage("WELCOME", kPlain));
  EXPECT_EQ(b.next(), boxMessage("WELCOME", kColonOne));
  for (RawClient* c : {&a, &b}) {
    EXPECT_EQ(c->next(), boxMessage("KICKOFF", kPlain));
    EXPECT_EQ(c->next(), boxMessage("YELLOW_CARD", kColonOne, 3));  // held until FIRST_HALF
    EXPECT_EQ(c->next(), boxMessage("FIRST_HALF", ""));
    EXPECT_EQ(c->next(), boxMessage("SUBSTITUTION", kPlain, 4));
    EXPECT_EQ(c->next(), boxMessage("SUBSTITUTION", kPlain, 5));
    EXPECT_EQ(c->next(), boxMessage("", kColonOne));
    EXPECT_EQ(c->next(), boxMessage("STOP", ""));
  }
  EXPECT_TRUE(exitedWith(box.stop(), 0)) << box.err();
  const nlohmann::json stats = box.stats();
  ASSERT_TRUE(stats.is_object()) << box.err();
  EXPECT_EQ(stats["teams"][kPlain]["connections"], 1);
  EXPECT_EQ(stats["teams"][kPlain]["worldstate_valid"], 2);
  EXPECT_EQ(stats["teams"][kPlain]["worldstate_invalid"], 2);
  EXPECT_EQ(stats["teams"][kPlain]["commands_sent"], 8);  // WELCOME + 7
  EXPECT_EQ(stats["teams"][kColonOne]["connections"], 1);
  EXPECT_EQ(stats["teams"][kColonOne]["worldstate_valid"], 0);
  EXPECT_EQ(stats["commands_broadcast"], 7);
  EXPECT_EQ(stats["script"]["sent"], 6);
  EXPECT_EQ(stats["script"]["left"], 0);
  std::remove(script.c_str());
}

TEST(RefboxTcp, ExitsAfterTheScriptWhenAskedTo) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  const std::string script = writeScript("0 STOP\n0.1 RESET\n");
  RefboxProcess box(
      slot, port,
      {"--script", script, "--exit-after-script", "--wait-teams", "1", "--welcome-delay-ms", "0"},
      false);
  RawClient a(port);
  EXPECT_EQ(a.next(), boxMessage("WELCOME", kPlain));
  EXPECT_EQ(a.next(), boxMessage("STOP", ""));
  EXPECT_EQ(a.next(), boxMessage("RESET", ""));
  EXPECT_TRUE(a.endsHere());
  const std::optional<int> status = box.wait();
  EXPECT_TRUE(exitedWith(status, 0)) << describeStatus(status) << box.err();
  EXPECT_EQ(box.stats()["script"]["sent"], 2);
  std::remove(script.c_str());
}

TEST(RefboxTcp, AThirdClientGetsResetAndIsClosedTheOthersStay) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefboxProcess box(slot, port, {"--welcome-delay-ms", "0"});
  RawClient a(port);
  RawClient b(port);
  ASSERT_TRUE(box.waitWelcomed(2)) << box.out();
  RawClient c(port);
  EXPECT_EQ(c.next(), boxMessage("RESET", ""));
  EXPECT_TRUE(c.endsHere());
  box.command("DROP_BALL");
  for (RawClient* client : {&a, &b}) {
    EXPECT_EQ(client->next(), boxMessage("WELCOME", client == &a ? kPlain : kColonOne));
    EXPECT_EQ(client->next(), boxMessage("RESET", ""));
    EXPECT_EQ(client->next(), boxMessage("DROP_BALL", ""));
  }
  EXPECT_TRUE(exitedWith(box.stop(), 0));
  EXPECT_EQ(box.stats()["connections_rejected"], 1);
}

TEST(RefboxTcp, ResetClosesEverySocketAndForgetsTheSides) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefboxProcess box(slot, port, {"--welcome-delay-ms", "0"});
  RawClient a(port);
  RawClient b(port);
  ASSERT_TRUE(box.waitWelcomed(2));
  box.command("RED_CARD A");  // held, then discarded by RESET
  box.command("RESET");
  for (RawClient* client : {&a, &b}) {
    ASSERT_TRUE(client->next());  // WELCOME
    EXPECT_EQ(client->next(), boxMessage("RESET", ""));
    EXPECT_TRUE(client->endsHere());
  }
  RawClient again(port);
  EXPECT_EQ(again.next(), boxMessage("WELCOME", kPlain));
  EXPECT_TRUE(exitedWith(box.stop(), 0));
}

TEST(RefboxTcp, APersonAtTheTerminal) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  RefboxProcess box(slot, port, {"--no-welcome"});
  RawClient a(port);
  ASSERT_TRUE(box.waitForStatus(
      [](const std::string& s) { return s.find("waiting for WELCOME") != std::string::npos; }));
  box.command("help");
  box.command("FOO A");
  box.command("goal a");
  box.command("RAW {\"command\": \"MYSTERY\"}");
  box.command("quit");
  EXPECT_EQ(a.next(), boxMessage("GOAL", kPlain));  // no WELCOME ever
  EXPECT_EQ(a.next(), "{\"command\": \"MYSTERY\"}");
  const std::optional<int> status = box.wait();  // "quit" ends the run
  EXPECT_TRUE(exitedWith(status, 0)) << describeStatus(status) << box.err();
  EXPECT_TRUE(a.endsHere());
  const std::string out = box.out();
  EXPECT_NE(out.find("SUBSTITUTION"), std::string::npos) << out;  // the help text
  EXPECT_NE(out.find("error: unknown command \"FOO\""), std::string::npos) << out;
  EXPECT_NE(out.find("sent"), std::string::npos) << out;
  EXPECT_EQ(box.stats()["raw_messages"], 1);
}

TEST(RefboxTcp, StatisticsLineOnStdoutWhenNoFileIsGiven) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  const std::string out = ::testing::TempDir() + "omni_refbox_stats_" + std::to_string(port);
  ChildProcess box("/bin/sh", {"-c", "exec '" OMNI_REFBOX_BIN "' --bind 127.0.0.1 --port " +
                                         std::to_string(port) + " >'" + out + "'"});
  RawClient a(port);
  ASSERT_TRUE(a.next());  // WELCOME
  EXPECT_TRUE(exitedWith(box.stop(SIGINT, kGuard), 0));
  const std::string text = readFile(out);
  const nlohmann::json stats = nlohmann::json::parse(text, nullptr, false);
  ASSERT_TRUE(stats.is_object()) << text;
  EXPECT_EQ(stats["teams"][kPlain]["connections"], 1);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // one line
  std::remove(out.c_str());
}

msg::ArbiterCall call(std::uint32_t seq, msg::RefereeCommand command, std::uint8_t team) {
  msg::ArbiterCall c;
  c.seq(seq);
  c.command(command);
  c.target_team(team);
  return c;
}

TEST(RefboxTcp, AutoSendsEachArbiterCallOnce) {
  DomainSlot slot;
  const int port = refboxPort(slot);
  dds::Participant field(dds::fieldDomain(slot.offset()), {.name = "refbox_test_arbiter"});
  dds::Writer<msg::ArbiterCall, msg::ArbiterCallPubSubType> calls(field, dds::TopicId::ArbiterCall);
  // Written before the box runs: transient local, they reach it when it starts, and wait for
  // the first WELCOME (--wait-teams 1).
  calls.write(call(1, msg::COMMAND_KICKOFF, 0));
  calls.write(call(1, msg::COMMAND_KICKOFF, 0));
  calls.write(call(2, msg::COMMAND_FIRST_HALF, msg::NO_TEAM));
  RefboxProcess box(slot, port, {"--auto", "--wait-teams", "1", "--welcome-delay-ms", "0"});
  RawClient a(port);
  EXPECT_EQ(a.next(), boxMessage("WELCOME", kPlain));
  EXPECT_EQ(a.next(), boxMessage("KICKOFF", kPlain));
  EXPECT_EQ(a.next(), boxMessage("FIRST_HALF", ""));
  calls.write(call(2, msg::COMMAND_STOP, msg::NO_TEAM));  // seq already taken
  calls.write(call(3, msg::COMMAND_WELCOME, 0));          // the box's own: refused
  calls.write(call(4, msg::COMMAND_GOAL, msg::NO_TEAM));  // no team: refused
  calls.write(call(5, msg::COMMAND_GAME_OVER, msg::NO_TEAM));
  EXPECT_EQ(a.next(), boxMessage("GAMEOVER", ""));
  EXPECT_TRUE(exitedWith(box.stop(), 0)) << box.err();
  const nlohmann::json stats = box.stats();
  EXPECT_EQ(stats["arbiter_calls"]["sent"], 3);
  EXPECT_EQ(stats["arbiter_calls"]["duplicate"], 2);
  EXPECT_EQ(stats["arbiter_calls"]["invalid"], 2);
}

}  // namespace
}  // namespace omni::test

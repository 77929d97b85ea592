// LegacyDecoder: one byte per command, upper case cyan, lower case magenta, '*' echoed, the
// old greeting, unknown bytes.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "referee_bridge/legacy_decoder.hpp"

namespace omni::referee_bridge {
namespace {

std::vector<LegacyEvent> messagesOf(LegacyDecoder& d, std::string_view bytes) {
  return d.feed(bytes);
}

TEST(LegacyDecoder, GlobalCommands) {
  LegacyDecoder d(0);
  const std::vector<LegacyEvent> e = messagesOf(d, "SsNL1234hezZ");
  const Command expected[] = {Command::Stop,
                              Command::Start,
                              Command::DropBall,
                              Command::Park,
                              Command::FirstHalf,
                              Command::SecondHalf,
                              Command::FirstHalfOvertime,
                              Command::SecondHalfOvertime,
                              Command::HalfTime,
                              Command::EndGame,
                              Command::GameOver,
                              Command::Reset};
  ASSERT_EQ(e.size(), std::size(expected));
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_EQ(e[i].kind, LegacyEvent::Kind::Message);
    EXPECT_EQ(e[i].message.command, expected[i]) << i;
    EXPECT_FALSE(e[i].message.target_slot) << i;
  }
}

TEST(LegacyDecoder, TeamCommandsByColourAndTheCyanSlot) {
  const std::pair<char, Command> letters[] = {
      {'K', Command::Kickoff},     {'F', Command::Freekick},   {'G', Command::Goalkick},
      {'T', Command::Throwin},     {'C', Command::Corner},     {'P', Command::Penalty},
      {'A', Command::Goal},        {'D', Command::Subgoal},    {'O', Command::Repair},
      {'I', Command::RepairEnd},   {'Y', Command::YellowCard}, {'R', Command::RedCard},
      {'B', Command::DoubleYellow}};
  for (const int cyan : {0, 1}) {
    LegacyDecoder d(cyan);
    for (const auto& [upper, command] : letters) {
      const char lower = static_cast<char>(upper - 'A' + 'a');
      const std::string both{upper, lower};
      const std::vector<LegacyEvent> e = d.feed(both);
      ASSERT_EQ(e.size(), 2u) << upper;
      EXPECT_EQ(e[0].message.command, command);
      EXPECT_EQ(e[0].message.target_slot, cyan) << upper;
      EXPECT_EQ(e[1].message.command, command);
      EXPECT_EQ(e[1].message.target_slot, 1 - cyan) << lower;
    }
  }
}

TEST(LegacyDecoder, StarIsEchoedAndWhitespaceIgnored) {
  LegacyDecoder d(0);
  const std::vector<LegacyEvent> e = d.feed(std::string("*\r\n \0S", 6));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].kind, LegacyEvent::Kind::Echo);
  EXPECT_EQ(e[1].message.command, Command::Stop);
}

TEST(LegacyDecoder, TheOldGreetingIsOneWelcomeEvenWhenSplit) {
  LegacyDecoder d(0);
  std::vector<LegacyEvent> all;
  for (const char c : std::string("Welcome..s")) {
    for (auto& e : d.feed(std::string_view(&c, 1))) all.push_back(e);
  }
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].message.command, Command::Welcome);
  EXPECT_EQ(all[1].message.command, Command::Start);
}

TEST(LegacyDecoder, APlainWIsAWelcomeAndTheNextCommandIsRead) {
  LegacyDecoder d(0);
  const std::vector<LegacyEvent> e = d.feed("WK");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].message.command, Command::Welcome);
  EXPECT_EQ(e[1].message.command, Command::Kickoff);
}

TEST(LegacyDecoder, UnknownBytes) {
  LegacyDecoder d(0);
  const std::vector<LegacyEvent> e = d.feed("x\x01\xff");
  ASSERT_EQ(e.size(), 3u);
  for (const LegacyEvent& ev : e) EXPECT_EQ(ev.kind, LegacyEvent::Kind::Unknown);
  EXPECT_EQ(e[2].byte, 0xff);
}

TEST(LegacyDecoder, RefusesASlotOtherThanZeroOrOne) {
  EXPECT_THROW(LegacyDecoder(2), std::invalid_argument);
}

}  // namespace
}  // namespace omni::referee_bridge

// The arbiter's calls: every RefereeCommand has its RefBox string (GAME_OVER as GAMEOVER, NONE
// as the empty command, WELCOME refused); slots become sides, NO_TEAM ""; robots checked; each
// seq taken once.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "arbiter_mapping.hpp"
#include "refbox_commands.hpp"

namespace omni::refbox {
namespace {

msg::ArbiterCall call(std::uint32_t seq, msg::RefereeCommand command,
                      std::uint8_t team = msg::NO_TEAM, std::uint8_t robot = 0) {
  msg::ArbiterCall c;
  c.seq(seq);
  c.sim_time_ns(static_cast<std::int64_t>(seq) * 20'000'000);
  c.command(command);
  c.target_team(team);
  c.robot(robot);
  return c;
}

TEST(ArbiterMapping, EveryCommandHasItsWireString) {
  const std::pair<msg::RefereeCommand, const char*> table[] = {
      {msg::COMMAND_NONE, ""},
      {msg::COMMAND_STOP, "STOP"},
      {msg::COMMAND_START, "START"},
      {msg::COMMAND_DROP_BALL, "DROP_BALL"},
      {msg::COMMAND_KICKOFF, "KICKOFF"},
      {msg::COMMAND_FREEKICK, "FREEKICK"},
      {msg::COMMAND_GOALKICK, "GOALKICK"},
      {msg::COMMAND_THROWIN, "THROWIN"},
      {msg::COMMAND_CORNER, "CORNER"},
      {msg::COMMAND_PENALTY, "PENALTY"},
      {msg::COMMAND_GOAL, "GOAL"},
      {msg::COMMAND_PARK, "PARK"},
      {msg::COMMAND_RESET, "RESET"},
      {msg::COMMAND_END_PART, "END_PART"},
      {msg::COMMAND_REPAIR, "REPAIR"},
      {msg::COMMAND_YELLOW_CARD, "YELLOW_CARD"},
      {msg::COMMAND_RED_CARD, "RED_CARD"},
      {msg::COMMAND_SUBSTITUTION, "SUBSTITUTION"},
      {msg::COMMAND_SUBGOAL, "SUBGOAL"},
      {msg::COMMAND_REPAIR_END, "REPAIR_END"},
      {msg::COMMAND_DOUBLE_YELLOW, "DOUBLE_YELLOW"},
      {msg::COMMAND_IS_ALIVE, "IS_ALIVE"},
      {msg::COMMAND_FIRST_HALF, "FIRST_HALF"},
      {msg::COMMAND_SECOND_HALF, "SECOND_HALF"},
      {msg::COMMAND_FIRST_HALF_OVERTIME, "FIRST_HALF_OVERTIME"},
      {msg::COMMAND_SECOND_HALF_OVERTIME, "SECOND_HALF_OVERTIME"},
      {msg::COMMAND_HALF_TIME, "HALF_TIME"},
      {msg::COMMAND_END_GAME, "END_GAME"},
      {msg::COMMAND_GAME_OVER, "GAMEOVER"},
  };
  std::set<int> covered;
  for (const auto& [command, name] : table) {
    const auto mapped = refboxCommandName(command);
    ASSERT_TRUE(mapped) << name;
    EXPECT_EQ(*mapped, name);
    EXPECT_TRUE(findCommand(*mapped)) << name;
    covered.insert(static_cast<int>(command));
  }
  EXPECT_FALSE(refboxCommandName(msg::COMMAND_WELCOME));
  covered.insert(static_cast<int>(msg::COMMAND_WELCOME));
  // The enum runs from COMMAND_NONE to COMMAND_WELCOME without gaps: every value is covered.
  EXPECT_EQ(covered.size(), static_cast<std::size_t>(msg::COMMAND_WELCOME) + 1);
  EXPECT_FALSE(refboxCommandName(static_cast<msg::RefereeCommand>(200)));
}

TEST(ArbiterMapping, SlotsBecomeSides) {
  ArbiterCallMapper mapper;
  const auto a = mapper.map(call(1, msg::COMMAND_KICKOFF, 0));
  ASSERT_EQ(a.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(a.request, (CommandRequest{"KICKOFF", TargetRef::onSide(0), {}}));
  const auto b = mapper.map(call(2, msg::COMMAND_GOAL, 1));
  ASSERT_EQ(b.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(b.request, (CommandRequest{"GOAL", TargetRef::onSide(1), {}}));
}

TEST(ArbiterMapping, CommandsForBothTeamsHaveNoTarget) {
  ArbiterCallMapper mapper;
  const auto stop = mapper.map(call(1, msg::COMMAND_STOP));
  ASSERT_EQ(stop.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(stop.request, (CommandRequest{"STOP", TargetRef::none(), {}}));
  const auto start = mapper.map(call(2, msg::COMMAND_START, 1));
  ASSERT_EQ(start.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(start.request.target, TargetRef::none());
}

TEST(ArbiterMapping, Robots) {
  ArbiterCallMapper mapper;
  const auto sub = mapper.map(call(1, msg::COMMAND_SUBSTITUTION, 0, 3));
  ASSERT_EQ(sub.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(sub.request.robots, std::vector<int>{3});
  const auto card = mapper.map(call(2, msg::COMMAND_YELLOW_CARD, 1, 2));
  ASSERT_EQ(card.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(card.request.robots, std::vector<int>{2});
  const auto plain_card = mapper.map(call(3, msg::COMMAND_RED_CARD, 1));
  ASSERT_EQ(plain_card.outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_TRUE(plain_card.request.robots.empty());
}

TEST(ArbiterMapping, InvalidCallsAreRefusedAndUseUpTheirSeq) {
  ArbiterCallMapper mapper;
  std::uint32_t seq = 0;
  for (const msg::ArbiterCall& bad :
       {call(++seq, msg::COMMAND_WELCOME, 0), call(++seq, msg::COMMAND_KICKOFF),
        call(++seq, msg::COMMAND_KICKOFF, 2), call(++seq, msg::COMMAND_STOP, 7),
        call(++seq, msg::COMMAND_SUBSTITUTION, 0), call(++seq, msg::COMMAND_IS_ALIVE, 1, 100),
        call(++seq, msg::COMMAND_GOAL, 0, 3), call(++seq, static_cast<msg::RefereeCommand>(99))}) {
    const auto result = mapper.map(bad);
    EXPECT_EQ(result.outcome, ArbiterCallMapper::Outcome::Invalid) << bad.seq();
    EXPECT_FALSE(result.reason.empty());
    EXPECT_EQ(mapper.lastSeq(), bad.seq());
  }
}

TEST(ArbiterMapping, EndPartIsSentAsTheRealBoxsEndPartButtonSendsIt) {
  ArbiterCallMapper mapper;
  std::uint32_t seq = 0;
  const auto end = [&] { return mapper.map(call(++seq, msg::COMMAND_END_PART)).request.command; };
  EXPECT_EQ(end(), "HALF_TIME");  // before any half: the first
  mapper.map(call(++seq, msg::COMMAND_FIRST_HALF));
  EXPECT_EQ(end(), "HALF_TIME");
  mapper.map(call(++seq, msg::COMMAND_SECOND_HALF));
  EXPECT_EQ(end(), "END_GAME");
  mapper.map(call(++seq, msg::COMMAND_FIRST_HALF_OVERTIME));
  EXPECT_EQ(end(), "HALF_TIME");
  mapper.map(call(++seq, msg::COMMAND_SECOND_HALF_OVERTIME));
  EXPECT_EQ(end(), "END_GAME");
}

TEST(ArbiterMapping, EachSeqOnce) {
  ArbiterCallMapper mapper;
  EXPECT_EQ(mapper.map(call(5, msg::COMMAND_STOP)).outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(mapper.map(call(5, msg::COMMAND_STOP)).outcome, ArbiterCallMapper::Outcome::Duplicate);
  EXPECT_EQ(mapper.map(call(4, msg::COMMAND_START)).outcome, ArbiterCallMapper::Outcome::Duplicate);
  EXPECT_EQ(mapper.map(call(7, msg::COMMAND_START)).outcome, ArbiterCallMapper::Outcome::Send);
  EXPECT_EQ(mapper.lastSeq(), 7U);
}

}  // namespace
}  // namespace omni::refbox

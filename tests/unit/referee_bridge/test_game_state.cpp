// GameStateKeeper: stages, last command and target, set piece owner, score, cards and repairs,
// command counter, WELCOME and the own id, RESET, connection changes.

#include <gtest/gtest.h>

#include <string>

#include "referee_bridge/game_state.hpp"

namespace omni::referee_bridge {
namespace {

constexpr const char* kOwn = "224.16.32.127";
constexpr const char* kOther = "224.16.32.127:1";

RefboxMessage cmd(Command c, std::string target = "", int robot = 0) {
  RefboxMessage m;
  m.command = c;
  m.target_team = std::move(target);
  m.robot_id = robot;
  return m;
}

TEST(GameState, StartsAsANotConnectedStopBeforeTheGame) {
  GameStateKeeper k(0, kOwn);
  EXPECT_EQ(k.state().stage, Stage::PreGame);
  EXPECT_EQ(k.state().last_command, Command::Stop);
  EXPECT_FALSE(k.state().connected);
  EXPECT_EQ(k.state().command_counter, 0u);
  EXPECT_EQ(k.state().set_piece_owner, kNoTeam);
  EXPECT_EQ(k.state().score, (std::array<std::uint8_t, 2>{0, 0}));
}

TEST(GameState, TargetTeamMapsToTheOwnOrTheOtherSlot) {
  for (const int slot : {0, 1}) {
    GameStateKeeper k(slot, kOwn);
    EXPECT_EQ(k.slotOf(kOwn), slot);
    EXPECT_EQ(k.slotOf(kOther), 1 - slot);
    EXPECT_EQ(k.slotOf("224.16.32.40"), 1 - slot);
    EXPECT_EQ(k.slotOf(""), kNoTeam);
  }
}

TEST(GameState, KickoffSequenceOfAMatchStart) {
  GameStateKeeper k(1, kOther);
  EXPECT_EQ(k.apply(cmd(Command::Kickoff, kOther), 10), Applied::Changed);
  EXPECT_EQ(k.state().last_command, Command::Kickoff);
  EXPECT_EQ(k.state().command_target_team, 1);
  EXPECT_EQ(k.state().set_piece_owner, 1);
  EXPECT_EQ(k.state().stamp_ns, 10);
  k.apply(cmd(Command::FirstHalf), 20);
  EXPECT_EQ(k.state().stage, Stage::FirstHalf);
  EXPECT_EQ(k.state().command_target_team, kNoTeam);
  EXPECT_EQ(k.state().set_piece_owner, 1);  // the kick-off is still pending
  k.apply(cmd(Command::Start), 30);
  EXPECT_EQ(k.state().last_command, Command::Start);
  EXPECT_EQ(k.state().set_piece_owner, 1);  // the taker of the restart stays known
  EXPECT_EQ(k.state().set_piece, Command::Kickoff);  // and what it takes
  EXPECT_EQ(k.state().command_counter, 3u);
  k.apply(cmd(Command::Stop), 40);
  EXPECT_EQ(k.state().set_piece_owner, kNoTeam);
  EXPECT_FALSE(k.state().set_piece.has_value());
}

TEST(GameState, StageTransitionsThroughAWholeGame) {
  GameStateKeeper k(0, kOwn);
  const std::pair<Command, Stage> steps[] = {
      {Command::FirstHalf, Stage::FirstHalf},
      {Command::HalfTime, Stage::HalfTime},
      {Command::SecondHalf, Stage::SecondHalf},
      {Command::EndGame, Stage::PostGame},
      {Command::FirstHalfOvertime, Stage::OvertimeFirstHalf},
      {Command::HalfTime, Stage::OvertimeHalfTime},
      {Command::SecondHalfOvertime, Stage::OvertimeSecondHalf},
      {Command::EndGame, Stage::PenaltyShootout},
      {Command::GameOver, Stage::PostGame},
  };
  for (const auto& [command, stage] : steps) {
    k.apply(cmd(command), 1);
    EXPECT_EQ(k.state().stage, stage) << commandName(command);
    EXPECT_EQ(k.state().last_command, command);
  }
}

TEST(GameState, SetPieceOwnerFollowsTheSetPiecesAndIsClearedByStoppages) {
  GameStateKeeper k(0, kOwn);
  for (const Command c : {Command::Kickoff, Command::Freekick, Command::Goalkick, Command::Throwin,
                          Command::Corner, Command::Penalty}) {
    k.apply(cmd(c, kOther), 1);
    EXPECT_EQ(k.state().set_piece_owner, 1) << commandName(c);
    k.apply(cmd(Command::YellowCard, kOwn, 2), 1);  // information commands keep it
    EXPECT_EQ(k.state().set_piece_owner, 1);
    k.apply(cmd(c, kOwn), 1);
    EXPECT_EQ(k.state().set_piece_owner, 0);
  }
  for (const Command c : {Command::Stop, Command::DropBall, Command::Park, Command::HalfTime,
                          Command::EndGame, Command::GameOver, Command::Reset}) {
    k.apply(cmd(Command::Corner, kOwn), 1);
    k.apply(cmd(c), 1);
    EXPECT_EQ(k.state().set_piece_owner, kNoTeam) << commandName(c);
  }
}

TEST(GameState, GoalAndSubgoalNeverBelowZero) {
  GameStateKeeper k(0, kOwn);
  k.apply(cmd(Command::Goal, kOwn), 1);
  k.apply(cmd(Command::Goal, kOwn), 1);
  k.apply(cmd(Command::Goal, kOther), 1);
  EXPECT_EQ(k.state().score, (std::array<std::uint8_t, 2>{2, 1}));
  k.apply(cmd(Command::Subgoal, kOther), 1);
  k.apply(cmd(Command::Subgoal, kOther), 1);
  k.apply(cmd(Command::Subgoal, kOwn), 1);
  EXPECT_EQ(k.state().score, (std::array<std::uint8_t, 2>{1, 0}));
  EXPECT_EQ(k.state().last_command, Command::Subgoal);
  EXPECT_EQ(k.state().command_target_team, 0);
}

TEST(GameState, CardsAndRepairsPerRobot) {
  GameStateKeeper k(0, kOwn);
  k.apply(cmd(Command::YellowCard, kOwn, 3), 1);
  EXPECT_EQ(k.state().command_robot, 3);
  k.apply(cmd(Command::YellowCard, kOther, 3), 1);
  k.apply(cmd(Command::DoubleYellow, kOwn, 3), 1);
  k.apply(cmd(Command::RedCard, kOther, 4), 1);
  k.apply(cmd(Command::Repair, kOwn, 5), 1);
  k.apply(cmd(Command::Repair, kOwn), 1);  // no robot named: robot 0 of the team
  ASSERT_EQ(k.state().penalties.size(), 5u);
  const auto find = [&](int team, int robot) {
    for (const RobotPenalty& p : k.state().penalties) {
      if (p.team == team && p.robot == robot) return p;
    }
    ADD_FAILURE() << team << "/" << robot;
    return RobotPenalty{};
  };
  EXPECT_EQ(find(0, 3).yellow_cards, 2);
  EXPECT_EQ(find(1, 3).yellow_cards, 1);
  EXPECT_TRUE(find(1, 4).red_card);
  EXPECT_TRUE(find(0, 5).in_repair);
  EXPECT_TRUE(find(0, 0).in_repair);
  k.apply(cmd(Command::RepairEnd, kOwn, 5), 1);
  EXPECT_FALSE(find(0, 5).in_repair);
}

TEST(GameState, ThePenaltyTableHoldsAtMost64Robots) {
  GameStateKeeper k(0, kOwn);
  for (int robot = 1; robot <= 40; ++robot) {
    k.apply(cmd(Command::YellowCard, kOwn, robot), 1);
    k.apply(cmd(Command::YellowCard, kOther, robot), 1);
  }
  EXPECT_EQ(k.state().penalties.size(), kMaxPenalties);
  EXPECT_EQ(k.penaltiesDropped(), 80u - kMaxPenalties);
  EXPECT_EQ(k.state().command_counter, 80u);
}

TEST(GameState, SubstitutionAndIsAliveCarryTheRobot) {
  GameStateKeeper k(0, kOwn);
  k.apply(cmd(Command::Substitution, kOther, 12), 1);
  EXPECT_EQ(k.state().last_command, Command::Substitution);
  EXPECT_EQ(k.state().command_target_team, 1);
  EXPECT_EQ(k.state().command_robot, 12);
  k.apply(cmd(Command::IsAlive, kOwn, 99), 1);
  EXPECT_EQ(k.state().command_robot, 99);
  EXPECT_TRUE(k.state().penalties.empty());
}

TEST(GameState, WelcomeSetsTheOwnIdOnlyAndRemapsLaterTargets) {
  GameStateKeeper k(0, kOwn);
  k.apply(cmd(Command::Kickoff, kOther), 1);  // before WELCOME: the configured id decides
  EXPECT_EQ(k.state().set_piece_owner, 1);
  const GameState before = k.state();
  EXPECT_EQ(k.apply(cmd(Command::Welcome, kOther), 2), Applied::OwnIdSet);
  EXPECT_EQ(k.state(), before);
  EXPECT_EQ(k.ownTeamId(), kOther);
  k.apply(cmd(Command::Kickoff, kOther), 3);
  EXPECT_EQ(k.state().set_piece_owner, 0);
  k.apply(cmd(Command::Goal, kOwn), 3);
  EXPECT_EQ(k.state().score, (std::array<std::uint8_t, 2>{0, 1}));
}

TEST(GameState, ATeamCommandWithoutAResolvableTeamChangesNothing) {
  GameStateKeeper k(0, kOwn);
  const GameState before = k.state();
  EXPECT_EQ(k.apply(cmd(Command::Goal), 1), Applied::NoTarget);
  EXPECT_EQ(k.apply(cmd(Command::Welcome), 1), Applied::NoTarget);  // legacy 'W'
  RefboxMessage bad = cmd(Command::Corner);
  bad.target_slot = 7;
  EXPECT_EQ(k.apply(bad, 1), Applied::NoTarget);
  EXPECT_EQ(k.state(), before);
  EXPECT_EQ(k.ownTeamId(), kOwn);
}

TEST(GameState, LegacySlotsNameTheTeamDirectly) {
  GameStateKeeper k(1, kOwn);
  RefboxMessage m = cmd(Command::Goal);
  m.target_slot = 0;
  k.apply(m, 1);
  EXPECT_EQ(k.state().score, (std::array<std::uint8_t, 2>{1, 0}));
}

TEST(GameState, ResetStartsOverButTheCounterKeepsCounting) {
  GameStateKeeper k(0, kOwn);
  k.onConnected(1);
  k.apply(cmd(Command::FirstHalf), 1);
  k.apply(cmd(Command::Goal, kOwn), 1);
  k.apply(cmd(Command::RedCard, kOther, 2), 1);
  k.apply(cmd(Command::Corner, kOther), 1);
  k.apply(cmd(Command::Reset), 5);
  const GameState& s = k.state();
  EXPECT_EQ(s.stage, Stage::PreGame);
  EXPECT_EQ(s.score, (std::array<std::uint8_t, 2>{0, 0}));
  EXPECT_TRUE(s.penalties.empty());
  EXPECT_EQ(s.set_piece_owner, kNoTeam);
  EXPECT_EQ(s.last_command, Command::Reset);
  EXPECT_EQ(s.command_counter, 5u);
  EXPECT_TRUE(s.connected);
  EXPECT_EQ(s.stamp_ns, 5);
}

TEST(GameState, ConnectionChangesAreASafeStopAndKeepTheGame) {
  GameStateKeeper k(0, kOwn);
  k.apply(cmd(Command::FirstHalf), 1);
  k.apply(cmd(Command::Goal, kOther), 1);
  k.apply(cmd(Command::Freekick, kOwn), 1);
  k.apply(cmd(Command::Start), 1);
  k.onDisconnected(7);
  EXPECT_FALSE(k.state().connected);
  EXPECT_EQ(k.state().last_command, Command::Stop);
  EXPECT_EQ(k.state().command_target_team, kNoTeam);
  EXPECT_EQ(k.state().set_piece_owner, kNoTeam);
  EXPECT_EQ(k.state().stamp_ns, 7);
  k.onConnected(8);
  EXPECT_TRUE(k.state().connected);
  EXPECT_EQ(k.state().last_command, Command::Stop);
  EXPECT_EQ(k.state().stage, Stage::FirstHalf);
  EXPECT_EQ(k.state().score, (std::array<std::uint8_t, 2>{0, 1}));
  EXPECT_EQ(k.state().command_counter, 4u);  // not commands of the box
}

TEST(GameState, RefusesABadSlot) {
  EXPECT_THROW(GameStateKeeper(2, kOwn), std::invalid_argument);
  EXPECT_THROW(GameStateKeeper(-1, kOwn), std::invalid_argument);
}

}  // namespace
}  // namespace omni::referee_bridge

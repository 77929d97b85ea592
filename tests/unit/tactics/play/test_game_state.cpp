// GameStateMachine: referee commands → play state, START after a prepared set piece, the
// information commands, duplicates and the disconnected bridge; penalties.

#include <gtest/gtest.h>

#include "play_fixtures.hpp"
#include "tactics/play/game_state.hpp"

namespace omni::tactics::play {
namespace {

using testing::referee;

TEST(GameState, StartsStoppedAndStopsOnStop) {
  GameStateMachine g(0);
  EXPECT_EQ(g.state().phase, Phase::kStopped);
  g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 1));
  EXPECT_EQ(g.state().phase, Phase::kPlaying);
  EXPECT_EQ(g.state().piece, SetPiece::kNone);
  g.update(referee(msg::COMMAND_STOP, msg::NO_TEAM, 2));
  EXPECT_EQ(g.state().phase, Phase::kStopped);
}

TEST(GameState, SetPiecesAreOursOnlyWhenTargetedAtTheOwnSlot) {
  const std::pair<msg::RefereeCommand, SetPiece> pieces[] = {
      {msg::COMMAND_KICKOFF, SetPiece::kKickOff},   {msg::COMMAND_FREEKICK, SetPiece::kFreeKick},
      {msg::COMMAND_GOALKICK, SetPiece::kGoalKick}, {msg::COMMAND_THROWIN, SetPiece::kThrowIn},
      {msg::COMMAND_CORNER, SetPiece::kCorner},     {msg::COMMAND_PENALTY, SetPiece::kPenalty}};
  std::uint32_t counter = 0;
  for (const auto& [command, piece] : pieces) {
    for (int team = 0; team < 2; ++team) {
      GameStateMachine g(team);
      g.update(referee(command, 1, ++counter));
      EXPECT_EQ(g.state().phase, Phase::kPrepare);
      EXPECT_EQ(g.state().piece, piece);
      EXPECT_EQ(g.state().ours, team == 1) << toString(piece);
    }
  }
}

TEST(GameState, StartAfterAPreparedSetPieceLeavesItPendingUntilTaken) {
  GameStateMachine g(0);
  g.update(referee(msg::COMMAND_KICKOFF, 0, 1));
  g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 2));
  EXPECT_EQ(g.state(), (PlayState{Phase::kPlaying, SetPiece::kKickOff, true}));
  // The bridge republishing the same state does not bring the restart back once taken.
  g.restartTaken();
  EXPECT_EQ(g.state(), (PlayState{Phase::kPlaying, SetPiece::kNone, false}));
  EXPECT_FALSE(g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 2)));
  EXPECT_EQ(g.state().piece, SetPiece::kNone);
}

TEST(GameState, AStartSeenWithoutItsPrepareLeavesTheBridgesSetPiecePending) {
  // A tactics that (re)started during an opponent free kick sees only START.
  msg::RefereeState start = referee(msg::COMMAND_START, msg::NO_TEAM, 7);
  start.set_piece(msg::COMMAND_FREEKICK);
  start.set_piece_owner(1);
  GameStateMachine theirs(0), ours(1);
  theirs.update(start);
  ours.update(start);
  EXPECT_EQ(theirs.state(), (PlayState{Phase::kPlaying, SetPiece::kFreeKick, false}));
  EXPECT_EQ(ours.state(), (PlayState{Phase::kPlaying, SetPiece::kFreeKick, true}));
  // No set piece pending (COMMAND_NONE), or a drop ball: plain play.
  for (const msg::RefereeCommand pending : {msg::COMMAND_NONE, msg::COMMAND_DROP_BALL}) {
    start.set_piece(pending);
    GameStateMachine g(0);
    g.update(start);
    EXPECT_EQ(g.state(), (PlayState{Phase::kPlaying, SetPiece::kNone, false}));
  }
}

TEST(GameState, DropBallPreparesAndStartPlaysWithoutPendingRestart) {
  GameStateMachine g(1);
  g.update(referee(msg::COMMAND_DROP_BALL, msg::NO_TEAM, 1));
  EXPECT_EQ(g.state(), (PlayState{Phase::kPrepare, SetPiece::kDropBall, false}));
  g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 2));
  EXPECT_EQ(g.state(), (PlayState{Phase::kPlaying, SetPiece::kNone, false}));
}

TEST(GameState, ParkAndTheEndOfAPartStop) {
  GameStateMachine g(0);
  g.update(referee(msg::COMMAND_PARK, msg::NO_TEAM, 1));
  EXPECT_EQ(g.state().phase, Phase::kPark);
  std::uint32_t counter = 1;
  for (const auto command : {msg::COMMAND_END_PART, msg::COMMAND_HALF_TIME, msg::COMMAND_RESET,
                             msg::COMMAND_GAME_OVER, msg::COMMAND_END_GAME}) {
    g.update(referee(msg::COMMAND_START, msg::NO_TEAM, ++counter));
    ASSERT_EQ(g.state().phase, Phase::kPlaying);
    g.update(referee(command, msg::NO_TEAM, ++counter));
    EXPECT_EQ(g.state().phase, Phase::kStopped) << static_cast<int>(command);
  }
}

TEST(GameState, AKickOffAnnouncedWithTheStartOfAHalfIsPrepared) {
  // The arbiter sends KICKOFF and SECOND_HALF in one go; the bridge's last command is then
  // SECOND_HALF.
  GameStateMachine g(0);
  g.update(referee(msg::COMMAND_HALF_TIME, msg::NO_TEAM, 1));
  g.update(referee(msg::COMMAND_KICKOFF, 1, 2));
  g.update(referee(msg::COMMAND_SECOND_HALF, msg::NO_TEAM, 3));
  EXPECT_EQ(g.state(), (PlayState{Phase::kPrepare, SetPiece::kKickOff, false}));
}

TEST(GameState, InformationCommandsKeepThePhase) {
  GameStateMachine g(0);
  g.update(referee(msg::COMMAND_FREEKICK, 1, 1));
  std::uint32_t counter = 1;
  for (const auto command :
       {msg::COMMAND_GOAL, msg::COMMAND_SUBGOAL, msg::COMMAND_YELLOW_CARD, msg::COMMAND_RED_CARD,
        msg::COMMAND_DOUBLE_YELLOW, msg::COMMAND_REPAIR, msg::COMMAND_REPAIR_END,
        msg::COMMAND_SUBSTITUTION, msg::COMMAND_IS_ALIVE, msg::COMMAND_WELCOME,
        msg::COMMAND_FIRST_HALF, msg::COMMAND_SECOND_HALF, msg::COMMAND_FIRST_HALF_OVERTIME,
        msg::COMMAND_SECOND_HALF_OVERTIME}) {
    EXPECT_FALSE(g.update(referee(command, 0, ++counter)));
    EXPECT_EQ(g.state(), (PlayState{Phase::kPrepare, SetPiece::kFreeKick, false}));
  }
}

TEST(GameState, ADisconnectedBridgeStops) {
  GameStateMachine g(0);
  g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 1));
  g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 1, /*connected=*/false));
  EXPECT_EQ(g.state().phase, Phase::kStopped);
  // After the reconnect the bridge says STOP; the robots hold it until a new command.
  g.update(referee(msg::COMMAND_STOP, msg::NO_TEAM, 1));
  EXPECT_EQ(g.state().phase, Phase::kStopped);
  g.update(referee(msg::COMMAND_START, msg::NO_TEAM, 2));
  EXPECT_EQ(g.state().phase, Phase::kPlaying);
}

TEST(GameState, PenaltiesNameRedCardsAndRepairsOfTheOwnTeam) {
  msg::RefereeState s = referee(msg::COMMAND_START, msg::NO_TEAM, 1);
  msg::RobotPenalty red;
  red.team(0);
  red.robot(3);
  red.red_card(true);
  msg::RobotPenalty repair;
  repair.team(1);
  repair.robot(2);
  repair.in_repair(true);
  msg::RobotPenalty yellow;
  yellow.team(0);
  yellow.robot(4);
  yellow.yellow_cards(1);
  s.penalties({red, repair, yellow});
  EXPECT_TRUE(penalized(s, 0, 3));
  EXPECT_TRUE(penalized(s, 1, 2));
  EXPECT_FALSE(penalized(s, 0, 2));
  EXPECT_FALSE(penalized(s, 0, 4));
  EXPECT_FALSE(penalized(s, 1, 3));
}

}  // namespace
}  // namespace omni::tactics::play

// Set-piece placements: the opponents' distance for every role and ball position, the own
// kick-off (taker behind the ball, everyone in the own half), drop ball, park positions.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "play_fixtures.hpp"
#include "tactics/play/field_player.hpp"
#include "tactics/play/set_pieces.hpp"

namespace omni::tactics::play {
namespace {

constexpr msg::Role kRoles[] = {msg::ROLE_GOALKEEPER, msg::ROLE_ATTACKER, msg::ROLE_SUPPORTER,
                                msg::ROLE_DEFENDER};

bool insideField(const Vec2& p) { return std::abs(p.x()) <= 9.0 && std::abs(p.y()) <= 6.0; }

PlacementQuery query(SetPiece piece, bool ours, msg::Role role, const Vec2& ball) {
  PlacementQuery q;
  q.piece = piece;
  q.ours = ours;
  q.role = role;
  q.ball = ball;
  return q;
}

TEST(SetPieces, OpponentSetPiecesKeepEveryFieldPlayerBeyondThreeMetres) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-8.8, 8.8), y(-5.8, 5.8);
  const SetPiece pieces[] = {SetPiece::kKickOff, SetPiece::kFreeKick, SetPiece::kGoalKick,
                             SetPiece::kThrowIn, SetPiece::kCorner, SetPiece::kPenalty};
  for (int team = 0; team < 2; ++team) {
    const PlayParams p = testing::params(team, 2);
    const Side side = Side::ofTeam(team);
    for (int trial = 0; trial < 300; ++trial) {
      for (const SetPiece piece : pieces) {
        PlacementQuery q;
        q.piece = piece;
        q.ours = false;
        q.ball = piece == SetPiece::kKickOff ? Vec2::Zero() : Vec2(x(rng), y(rng));
        q.attacker = Vec2(x(rng), y(rng));
        for (const msg::Role role : kRoles) {
          q.role = role;
          for (int d = 0; d < 2; ++d) {
            q.defender_index = d;
            q.defender_count = 2;
            const Placement pl = setPiecePlacement(p, side, q);
            ASSERT_TRUE(insideField(pl.position));
            if (role == msg::ROLE_GOALKEEPER) {
              EXPECT_NEAR(pl.position.x(), side.ownGoal().x() + side.sign * 0.35, 1e-9);
              continue;
            }
            EXPECT_GE((pl.position - q.ball).norm(), 3.3 - 1e-6)
                << toString(piece) << " role " << role << " ball " << q.ball.transpose();
            if (piece == SetPiece::kKickOff) {
              EXPECT_LE(side.sign * pl.position.x(), 1e-9);
            }
          }
        }
      }
    }
  }
}

TEST(SetPieces, OwnKickOffTakerWaitsBehindTheBallEveryoneElseInTheOwnHalf) {
  for (int team = 0; team < 2; ++team) {
    const PlayParams p = testing::params(team, 2);
    const Side side = Side::ofTeam(team);
    PlacementQuery q = query(SetPiece::kKickOff, true, msg::ROLE_ATTACKER, Vec2::Zero());
    const Placement taker = setPiecePlacement(p, side, q);
    EXPECT_NEAR((taker.position - q.ball).norm(), p.set_piece_behind, 1e-9);
    EXPECT_LT(side.sign * taker.position.x(), 0.0);  // behind: on the own side
    EXPECT_NEAR(core::angleDiff(taker.heading, team == 0 ? 0.0 : std::numbers::pi), 0.0, 1e-9);
    for (const msg::Role role : {msg::ROLE_SUPPORTER, msg::ROLE_DEFENDER}) {
      q.role = role;
      const Placement pl = setPiecePlacement(p, side, q);
      EXPECT_LE(side.sign * pl.position.x(), -0.3 + 1e-9) << role;
      EXPECT_GE((pl.position - q.ball).norm(), 1.0) << role;
    }
  }
}

// A ball estimate a few centimetres either side of the long axis (a kick-off) must not move the
// supporter to the other side of the field: the role assignment follows its place.
TEST(SetPieces, TheSupportersSideDoesNotFlipWithBallNoiseNearTheLongAxis) {
  const PlayParams p = testing::params(0, 2);
  const Side side = Side::ofTeam(0);
  PlacementQuery q = query(SetPiece::kKickOff, true, msg::ROLE_SUPPORTER, Vec2(0.01, -0.04));
  const Vec2 below = setPiecePlacement(p, side, q).position;
  q.ball = Vec2(-0.02, 0.04);
  const Vec2 above = setPiecePlacement(p, side, q).position;
  EXPECT_NEAR((above - below).norm(), 0.0, 0.1);
  EXPECT_NEAR((supporterPosition(side, Vec2(1.0, 0.04), std::nullopt) -
               supporterPosition(side, Vec2(1.0, -0.04), std::nullopt)).norm(), 0.08, 1e-9);
  // Well off the axis it still goes to the far side.
  EXPECT_GT(supporterPosition(side, Vec2(1.0, -2.0), std::nullopt).y(), 0.0);
  EXPECT_LT(supporterPosition(side, Vec2(1.0, 2.0), std::nullopt).y(), 0.0);
  EXPECT_EQ(supportSide(0.49), 1.0);
  EXPECT_EQ(supportSide(0.51), -1.0);
}

TEST(SetPieces, DropBallKeepsTheDropDistanceAttackerOnTheOwnSide) {
  const PlayParams p = testing::params(0, 2);
  const Side side = Side::ofTeam(0);
  PlacementQuery q;
  q.piece = SetPiece::kDropBall;
  q.ball = {2.0, 1.0};
  for (const msg::Role role : {msg::ROLE_ATTACKER, msg::ROLE_SUPPORTER, msg::ROLE_DEFENDER}) {
    q.role = role;
    const Placement pl = setPiecePlacement(p, side, q);
    EXPECT_GE((pl.position - q.ball).norm(), p.drop_ball_distance - 1e-9) << role;
  }
  q.role = msg::ROLE_ATTACKER;
  EXPECT_LT(setPiecePlacement(p, side, q).position.x(), q.ball.x());
}

TEST(SetPieces, ARobotInsideTheCircleLeavesItTheShortestWay) {
  const PlayParams p = testing::params(0, 2);
  const Side side = Side::ofTeam(0);
  PlacementQuery q = query(SetPiece::kGoalKick, false, msg::ROLE_ATTACKER, {7.5, 2.0});
  q.robot = Vec2(7.0, 2.5);  // right next to the ball, on the field side
  const Placement pl = setPiecePlacement(p, side, q);
  const Vec2 out = pl.position - q.ball;
  EXPECT_NEAR(out.norm(), p.set_piece_distance + kEscapeMargin, 1e-9);
  const Vec2 was = *q.robot - q.ball;
  EXPECT_NEAR(std::atan2(out.y(), out.x()), std::atan2(was.y(), was.x()), 1e-9);  // radially
  q.robot = Vec2(2.0, 0.0);  // outside: its usual place
  EXPECT_GE((setPiecePlacement(p, side, q).position - q.ball).norm(), p.set_piece_distance - 1e-9);
}

TEST(SetPieces, KeepDistanceFindsRoomInACorner) {
  const Side side = Side::ofTeam(1);
  const Vec2 ball(8.9, 5.9);
  const Vec2 p = keepDistance(side, {8.5, 5.5}, ball, 3.3, 0.5);
  EXPECT_GE((p - ball).norm(), 3.3 - 1e-9);
  EXPECT_TRUE(std::abs(p.x()) <= 8.5 + 1e-9 && std::abs(p.y()) <= 5.5 + 1e-9);
}

TEST(SetPieces, ParkPositionsAreInTheOwnHalfAtTheTouchLineAndApart) {
  for (int team = 0; team < 2; ++team) {
    const Side side = Side::ofTeam(team);
    for (int robot = 1; robot <= 8; ++robot) {
      const Vec2 p = parkPosition(side, robot);
      EXPECT_LT(side.sign * p.x(), 0.0);
      EXPECT_NEAR(p.y(), -5.5, 1e-9);
      if (robot > 1) {
        EXPECT_NEAR((p - parkPosition(side, robot - 1)).norm(), 1.0, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace omni::tactics::play

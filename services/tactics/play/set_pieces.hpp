#pragma once
// Where each role stands while the referee prepares a restart, and the park positions.
//
// Own set piece (PREPARE, ours): the attacker (the taker) waits set_piece_behind behind the
//  ball on the line opponent goal → ball, facing the goal; the supporter goes to a receiving
//  position (kReceiveAhead towards the goal, kReceiveSide to the far side; at a kick-off in
//  the own half); defenders and goalkeeper to their usual places. The ball is a small keep-out
//  disc: nobody touches it before START.
// Opponent set piece (PREPARE theirs, and PLAYING until their restart is taken): every field
//  player's usual place (the attacker: between ball and own goal) pushed out to at least
//  set_piece_distance from the ball (3 m rule plus margin) and inside the field; routes keep
//  out of that circle. A robot still inside the circle first leaves it the shortest way
//  (radially, kEscapeMargin beyond it), then walks round to its place. The goalkeeper stands
//  in its goal (the keeper line's centre).
// Drop ball: the same with drop_ball_distance for everyone; the attacker waits behind the ball
//  on the own side, ready for START.
// Kick-off (either team): everyone in the own half (x·sign ≤ −kHalfMargin), except the own
//  taker right behind the ball.
// Park: in the own half next to the touch line at y = −(width/2 − kParkInset), 1 m apart by
//  robot number, facing the field.

#include <optional>
#include <vector>

#include "core/planning/field_map.hpp"
#include "msg/team_mate.h"
#include "tactics/play/game_state.hpp"
#include "tactics/play/play_params.hpp"

namespace omni::tactics::play {

inline constexpr double kReceiveAhead = 1.5;  ///< [m]
inline constexpr double kReceiveSide = 2.5;   ///< [m]
inline constexpr double kHalfMargin = 0.3;    ///< [m]
inline constexpr double kParkInset = 0.5;     ///< [m]
inline constexpr double kEscapeMargin = 0.2;  ///< [m]

struct Placement {
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
  std::vector<core::CircleObstacle> keep_out;
  msg::Intention intention = msg::INTENTION_MOVE;
};

struct PlacementQuery {
  msg::Role role = msg::ROLE_NONE;
  SetPiece piece = SetPiece::kNone;
  bool ours = false;
  Vec2 ball = Vec2::Zero();
  std::optional<Vec2> robot;           ///< where the robot is now (none: the place only)
  std::optional<Vec2> attacker;        ///< the own attacker's position
  int defender_index = 0;
  int defender_count = 1;
};

/// The placement for one robot (see above).
Placement setPiecePlacement(const PlayParams& params, const Side& side, const PlacementQuery& q);

/// p moved out to at least `radius` from `ball` and kept `margin` inside the field; if the
/// field edge leaves no room straight out, the nearest free point on the circle towards the
/// own goal side.
Vec2 keepDistance(const Side& side, const Vec2& p, const Vec2& ball, double radius, double margin);

/// The park position of `robot`.
Vec2 parkPosition(const Side& side, int robot);

}  // namespace omni::tactics::play

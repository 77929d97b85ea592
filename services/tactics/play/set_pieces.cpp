#include "tactics/play/set_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tactics/play/field_player.hpp"
#include "tactics/play/goalkeeper.hpp"

namespace omni::tactics::play {
namespace {

constexpr double kFieldMargin = 0.5;     // placements stay this far inside the lines [m]
constexpr double kRoutingSlack = 0.45;   // keep-out radius below the distance: μ = r + 0.35 [m]
constexpr double kTouchDisc = 0.12;      // the ball's own keep-out disc [m]

Vec2 ownHalf(const Side& side, const Vec2& p) {
  const double limit = -kHalfMargin;  // sign·x ≤ −margin
  if (side.sign * p.x() <= limit) return p;
  return {side.sign * limit, p.y()};
}

Vec2 usualPlace(const Side& side, const PlacementQuery& q, double distance) {
  switch (q.role) {
    case msg::ROLE_SUPPORTER: return supporterPosition(side, q.ball, q.attacker);
    case msg::ROLE_DEFENDER:
      return defenderPosition(side, q.ball, q.defender_index, q.defender_count);
    default: {  // the attacker blocks between ball and own goal
      Vec2 d = side.ownGoal() - q.ball;
      if (d.norm() < 1e-6) d = Vec2(-side.sign, 0.0);
      return q.ball + d.normalized() * distance;
    }
  }
}

}  // namespace

Vec2 keepDistance(const Side& side, const Vec2& p, const Vec2& ball, double radius, double margin) {
  const auto ok = [&](const Vec2& c) {
    return (c - ball).norm() >= radius - 1e-9 && (side.clampInside(c, margin) - c).norm() < 1e-9;
  };
  Vec2 out = side.clampInside(p, margin);
  if ((out - ball).norm() >= radius) return out;
  Vec2 dir = out - ball;
  if (dir.norm() < 1e-6) dir = side.ownGoal() - ball;
  if (dir.norm() < 1e-6) dir = Vec2(-side.sign, 0.0);
  const double base = std::atan2(dir.y(), dir.x());
  for (int k = 0; k <= 24; ++k) {  // 0, +15°, −15°, +30°, ... round the circle
    const double step = (k + 1) / 2 * (std::numbers::pi / 12.0) * (k % 2 == 1 ? 1.0 : -1.0);
    const Vec2 c = ball + core::unitVector(base + step) * radius;
    if (ok(c)) return c;
  }
  return ball + core::unitVector(base) * radius;  // the field leaves no room: straight out
}

Vec2 parkPosition(const Side& side, int robot) {
  const double x = -side.sign * (0.5 + 1.0 * robot);
  return {x, -(side.field.width / 2.0 - kParkInset)};
}

Placement setPiecePlacement(const PlayParams& params, const Side& side, const PlacementQuery& q) {
  Placement out;
  const bool kickoff = q.piece == SetPiece::kKickOff;
  const bool drop = q.piece == SetPiece::kDropBall;
  const Vec2 to_goal = side.opponentGoal() - q.ball;
  const Vec2 u = to_goal.norm() > 1e-6 ? Vec2(to_goal.normalized()) : Vec2(side.sign, 0.0);

  if (q.role == msg::ROLE_GOALKEEPER) {
    const Goalkeeper keeper(params);
    out.position = q.ours || drop ? keeper.guardPoint(side, q.ball)
                                  : Vec2(side.ownGoal().x() + side.sign * kLineOffset, 0.0);
    out.heading = headingTo(out.position, q.ball);
    out.intention = msg::INTENTION_BLOCK;
    return out;
  }
  if (q.ours && !drop) {
    out.keep_out = {{q.ball, kTouchDisc}};
    if (q.role == msg::ROLE_ATTACKER) {
      out.position = side.clampInside(q.ball - u * params.set_piece_behind, 0.3);
      out.heading = std::atan2(u.y(), u.x());
      out.intention = msg::INTENTION_PASS;
      return out;
    }
    if (q.role == msg::ROLE_SUPPORTER) {
      const double lateral = supportSide(q.ball.y());
      out.position = kickoff ? Vec2(-side.sign * 1.0, lateral * kReceiveSide)
                             : side.clampInside(q.ball + Vec2(side.sign * kReceiveAhead,
                                                              lateral * kReceiveSide),
                                                kFieldMargin);
      out.heading = headingTo(out.position, q.ball);
      out.intention = msg::INTENTION_RECEIVE;
      out.position = keepDistance(side, out.position, q.ball, 1.5, kFieldMargin);
      if (kickoff) out.position = ownHalf(side, out.position);
      return out;
    }
    out.position = defenderPosition(side, q.ball, q.defender_index, q.defender_count);
    if (kickoff) out.position = ownHalf(side, out.position);
    out.heading = headingTo(out.position, q.ball);
    out.intention = msg::INTENTION_BLOCK;
    return out;
  }
  const double radius = drop ? params.drop_ball_distance : params.set_piece_distance;
  Vec2 p = q.role == msg::ROLE_ATTACKER && drop ? Vec2(q.ball - u * radius)
                                                : usualPlace(side, q, radius);
  p = keepDistance(side, p, q.ball, radius, kFieldMargin);
  if (kickoff) p = keepDistance(side, ownHalf(side, p), q.ball, radius, kFieldMargin);
  if (q.robot && (*q.robot - q.ball).norm() < radius) {
    p = keepDistance(side, *q.robot, q.ball, radius + kEscapeMargin, kFieldMargin);
  }
  out.position = p;
  out.heading = headingTo(p, q.ball);
  out.keep_out = {{q.ball, std::max(radius - kRoutingSlack, kTouchDisc)}};
  out.intention = msg::INTENTION_BLOCK;
  return out;
}

}  // namespace omni::tactics::play

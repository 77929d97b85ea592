#pragma once
// The field players' behaviours in open play.
//
// Attacker (ch. 7):
//  - A ball rolling at the robot (a pass, a rebound; skills.hpp receivePoint) is received:
//    stand on its track facing it and give way as it arrives (receiveBall).
//  - Catch from behind: the approach point A lies approach_distance behind the ball on the
//    line opponent goal → ball (the ball's position predicted by where it rolls while the
//    robot gets there). Within kLineBand of a line the line's outward part of that
//    direction is dropped (the robot comes in along the touch line, or from the field side at
//    an end line beside the goal), so it never pushes the ball out; A is kept on the field
//    (0.2 m inside the lines) and the final approach runs along A → ball.
//    A contested ball (an obstacle within kContestEnter of it on the goal side, leaving at
//    kContestExit) is approached from the side: the direction turned by kContestAngle to the
//    side with more room, kept while the contest lasts, so two robots do not push it
//    head-on. Until the robot is behind the ball, close to that line and facing the
//    ball, it drives to A around the obstacles with the ball itself as a keep-out disc, so it
//    walks round the ball on the side away from the goal instead of pushing it. Then the slow
//    final approach: straight at the ball at capture_speed (plus the ball's own velocity),
//    facing it, so the front meets it slowly inside the capture angle.
//  - Holding the ball (seen at the front near E for two cycles in a row):
//      within shoot_range of the goal with a free lane into it → turn about E towards the
//      freest aim point and kick (shoot_strength) only when aligned: the robot's heading ray
//      from the ball crosses the goal line between the posts (kShotPostMargin inside) along a
//      free lane, within kShotTolerance of the aim, and the ball is in the kick region;
//      otherwise dribble (Dribbler, ch. 7.3) towards the shooting spot in front of the goal;
//      blocked (no collision-free route, or an obstacle within kBlockDistance ahead of E) or
//      asked to pass (own restart) → pass to the best team mate with a free lane: turn about E
//      towards it and kick with the weakest strength that still arrives at
//      pass_arrival_speed over the carpet (rolling_deceleration), at most max_pass_strength.
//    Once a pass has begun the attacker sticks to it (the same mate, while its lane stays
//    free) for at most kPassCommitNs, so that turning away from the block does not flip it
//    back to dribbling half-way.
//  - A contested ball (an obstacle within kContestExit of it) that is in the kick region while
//    the robot faces the opponent goal within kPokeAngle, with the first kPokeLane of the lane
//    ahead free (the rival beside, not in front), is kicked at once, before it is held:
//    a shot (shoot_strength) when aligned with a free goal within range, else a poke
//    (kPokeStrength) into the opponent half; two robots pushing the ball between them
//    otherwise keep it there.
//  - After any kick no new kick for kKickCooldownNs (the ball needs a moment to leave).
// Supporter: a pass position between the ball and the opponent goal, kSupportAhead towards the
//  goal and kSupportSide to the side away from the attacker, facing the ball; a ball rolling
//  at it is received as the attacker does (Player).
// Defender: on the line own goal → ball, 40 % of the way (between kDefendMin and
//  kDefendMax from the goal), several defenders side by side 1 m apart, facing the ball.

#include <cstdint>
#include <optional>

#include "tactics/play/dribbler.hpp"
#include "tactics/play/skills.hpp"

namespace omni::tactics::play {

inline constexpr double kShotPostMargin = 0.25;  ///< [m] inside each post
inline constexpr double kLineBand = 0.6;         ///< [m] a ball this close to a line is "at" it
inline constexpr double kContestEnter = 0.5;     ///< [m] obstacle surface to ball centre
inline constexpr double kContestExit = 0.8;      ///< [m]
inline constexpr double kContestAngle = 1.0;     ///< [rad]
inline constexpr double kPokeAngle = 0.7;        ///< [rad]
inline constexpr int kPokeStrength = 60;         ///< ≈ 4.7 m/s in field_sim
inline constexpr double kPokeLane = 2.0;         ///< [m]
inline constexpr double kShotTolerance = 0.12;   ///< [rad]
inline constexpr double kBlockDistance = 1.0;    ///< [m]
inline constexpr std::int64_t kKickCooldownNs = 1'000'000'000;
inline constexpr std::int64_t kPassCommitNs = 3'000'000'000;
inline constexpr double kSupportAhead = 3.0;     ///< [m]
inline constexpr double kSupportSide = 3.0;      ///< [m]
inline constexpr double kSideDeadband = 0.5;     ///< [m], see supportSide()
inline constexpr double kDefendMin = 3.0;        ///< [m]
inline constexpr double kDefendMax = 5.0;        ///< [m]

struct AttackContext {
  bool must_pass = false;  ///< own restart: pass to a team mate if there is one
};

struct PassTarget {
  int robot = 0;
  Vec2 position = Vec2::Zero();
};

class Attacker {
 public:
  explicit Attacker(const PlayParams& params);

  BehaviourOutput step(const Situation& s, const AttackContext& context, Navigator& navigator,
                       const Motion& motion);

  bool hasBall() const { return has_ball_; }
  /// The last step kicked.
  bool kicked() const { return kicked_; }

  /// A behind the ball at `ball` (see above).
  Vec2 approachPoint(const Side& side, const Vec2& ball) const;
  /// The freest aim point in the opponent goal seen from the ball, if any lane is free.
  std::optional<Vec2> shotTarget(const Situation& s) const;
  /// The robot's heading ray from the ball enters the goal between the posts along a free lane.
  bool alignedWithFreeGoal(const Situation& s) const;
  /// The team mate to pass to, if one stands free.
  std::optional<PassTarget> passTarget(const Situation& s) const;

 private:
  BehaviourOutput catchBall(const Situation& s, Navigator& navigator, const Motion& motion);
  BehaviourOutput kickTowards(const Situation& s, const Vec2& aim, bool aligned, int strength,
                              msg::Intention intention, const Motion& motion);
  bool obstacleAhead(const Situation& s) const;
  bool kickAllowed(const Situation& s) const;
  /// The kick strength for a contested ball at the front (see above), 0 for none.
  int pokeStrength(const Situation& s) const;
  bool passable(const Situation& s, const MateView& m) const;

  PlayParams params_;
  Dribbler dribbler_;
  int front_cycles_ = 0;
  bool has_ball_ = false;
  bool kicked_ = false;
  std::int64_t last_kick_ns_ = -1;
  std::optional<int> passing_to_;
  int contest_side_ = 0;  ///< 0: no contest; ±1: approaching from the left / right
  std::int64_t pass_started_ns_ = 0;
};

/// The direction the attacker approaches a ball at `ball` along (see above), unit.
Vec2 approachDirection(const Side& side, const Vec2& ball);
/// The supporter's pass position for a ball at `ball` with the attacker at `attacker`.
Vec2 supporterPosition(const Side& side, const Vec2& ball, const std::optional<Vec2>& attacker);

/// The side (−1 or +1 in y) a supporting robot takes, away from y_ref (the attacker's or the
/// ball's y): −1 only above kSideDeadband. With the ball near the long axis (a kick-off) a plain
/// sign flipped with every centimetre of estimate noise, and with it the supporter's place and
/// the cheapest role assignment; team mates with slightly different estimates then disagreed on
/// who takes the kick-off.
double supportSide(double y_ref);
/// Defender `index` of `count`'s position for a ball at `ball`.
Vec2 defenderPosition(const Side& side, const Vec2& ball, int index, int count);

}  // namespace omni::tactics::play

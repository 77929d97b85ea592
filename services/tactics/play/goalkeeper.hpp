#pragma once
// Goalkeeper: the reactive condition-action rules of thesis ch. 2.2.3 ("a reactive
// behavior-based system based on simple condition-action rules, which mainly depends on the
// ball's position in the environment model"). The thesis names the rules' purpose but not
// their numbers; these are the rules, first match wins:
//  1. no ball known                      → stand at the centre of the keeper line, facing the
//                                          field;
//  2. the ball rolls towards the own goal (speed ≥ kInterceptSpeed, heading for the goal
//     mouth widened by kPostMargin)      → intercept: the point where its track crosses the
//                                          keeper line, at full speed (translation first);
//  3. the ball is close (within kClearDistance of the keeper and inside the penalty area) and
//     slow (< kClearSpeed)               → clear: drive onto it facing away from the goal and
//                                          kick (clear_strength) once it is in the kick
//                                          region;
//  4. otherwise                          → on the keeper line between ball and goal centre:
//                                          where the line goal centre → ball crosses it, y
//                                          within the posts, facing the ball.
// The keeper line runs kLineOffset in front of the goal line. It never turns its back to the
// field: every heading is limited to kMaxHeadingOffField from the direction into the field,
// and it clears only a ball in front of it. No path planner: the keeper stays in its goal,
// where the planner's border zone would forbid it.

#include "tactics/play/motion.hpp"
#include "tactics/play/skills.hpp"

namespace omni::tactics::play {

inline constexpr double kLineOffset = 0.35;      ///< keeper line in front of the goal line [m]
inline constexpr double kInterceptSpeed = 0.3;   ///< [m/s]
inline constexpr double kPostMargin = 0.3;       ///< [m]
inline constexpr double kClearDistance = 1.5;    ///< [m]
inline constexpr double kClearSpeed = 0.5;       ///< [m/s]
inline constexpr double kMaxHeadingOffField = 1.2;  ///< [rad]

enum class KeeperRule { kNoBall, kIntercept, kClear, kGuard };

class Goalkeeper {
 public:
  explicit Goalkeeper(const PlayParams& params);

  BehaviourOutput step(const Situation& s, const Motion& motion);
  /// The rule the last step applied.
  KeeperRule rule() const { return rule_; }

  /// The guard point on the keeper line for a ball at `ball` (rule 4).
  Vec2 guardPoint(const Side& side, const Vec2& ball) const;
  /// Where a ball rolling with `ball` crosses the keeper line heading for the goal, if it does.
  std::optional<Vec2> interceptPoint(const Side& side, const BallView& ball) const;

 private:
  PlayParams params_;
  KeeperRule rule_ = KeeperRule::kNoBall;
  std::int64_t last_kick_ns_ = -1;
};

}  // namespace omni::tactics::play

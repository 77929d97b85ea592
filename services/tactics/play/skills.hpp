#pragma once
// Small pieces the behaviours share: driving to a point around obstacles, free lanes for the
// ball, where a rolling ball will be, and the ball's place at the robot's front.

#include <optional>
#include <vector>

#include "core/planning/field_map.hpp"
#include "msg/team_mate.h"
#include "tactics/play/motion.hpp"
#include "tactics/play/navigator.hpp"
#include "tactics/play/situation.hpp"

namespace omni::tactics::play {

/// What a behaviour does this cycle.
struct BehaviourOutput {
  MotionCommand command;
  int kick = 0;  ///< 0 or 1..128
  msg::Intention intention = msg::INTENTION_IDLE;
  Vec2 target = Vec2::Zero();
};

/// Look-ahead of the go-to along a planned route [m]; closer targets are driven to directly.
inline constexpr double kRouteLookahead = 0.6;
/// Ball radius [m] (MSL size 5), for lanes.
inline constexpr double kBallRadius = 0.11;

/// Drive to `target` (heading `heading`) along a route around the obstacles and `keep_out`.
MotionCommand navigateTo(const Situation& s, Navigator& navigator, const Motion& motion,
                         const Vec2& target, double heading, double max_speed,
                         const std::vector<core::CircleObstacle>& keep_out = {});

/// Clearance of the ball's lane from `from` to `to`: the smallest gap between the rolling
/// ball and an obstacle along it [m] (negative: blocked), ignoring obstacles within
/// `ignore_radius` of `to` (the receiver itself). +∞ without obstacles.
double laneClearance(const std::vector<ObstacleView>& obstacles, const Vec2& from, const Vec2& to,
                     double ignore_radius = 0.0);

/// Where a ball rolling with constant deceleration is after `t` seconds (it stops, never
/// reverses).
Vec2 predictBall(const BallView& ball, double t, double deceleration);

/// The ball in the robot frame is held at the front (near E, within the mouth).
bool ballAtFront(const Vec2& ball_local, double ball_distance);
/// The ball in the robot frame is inside the kicker's reach (field_sim's kick region, with a
/// margin).
bool ballInKickRegion(const Vec2& ball_local, double ball_distance);

/// Heading from a to b.
double headingTo(const Vec2& a, const Vec2& b);

/// Receiving a rolling ball: it counts as coming when it rolls at ≥ kReceiveSpeed towards the
/// robot and its track passes within kReceiveReach of the robot's centre.
inline constexpr double kReceiveSpeed = 0.5;    ///< [m/s]
inline constexpr double kReceiveReach = 1.5;    ///< [m]
/// Within this distance the receiver gives way along the track at the ball's speed minus
/// kCushionSlip, so the ball meets the front slower than field_sim's capture speed.
inline constexpr double kCushionDistance = 1.0;  ///< [m]
inline constexpr double kCushionSlip = 0.3;      ///< [m/s]

/// The point of the coming ball's track nearest to the robot, where point E is to meet it,
/// or nothing when the ball is not coming (see above).
std::optional<Vec2> receivePoint(const Situation& s, double ball_distance);
/// Drive so that E stands at `point` facing the ball, and cushion it (intention RECEIVE).
BehaviourOutput receiveBall(const Situation& s, const Vec2& point, const PlayParams& params,
                            const Motion& motion);

}  // namespace omni::tactics::play

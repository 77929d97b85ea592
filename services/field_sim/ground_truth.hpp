#pragma once
// What the field simulator knows after each tick: the true state of every body, the events of
// the tick and each robot's sensor output. Experiment tools compute their metrics from this.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "field_sim/drive_command.hpp"
#include "field_sim/sensor_output.hpp"

namespace omni::field_sim {

using core::Pose2;

/// Which command drove a robot during the tick.
enum class CommandSource {
  kFresh,    ///< a valid command for this tick
  kHeld,     ///< none: the last valid one, younger than command_hold_s (its kick not repeated)
  kStopped,  ///< none for command_hold_s or more (or never): zero velocity
};

/// One robot at the end of a tick.
struct RobotTruth {
  RobotKey robot;
  Pose2 pose;                                                  ///< world frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< robot frame (ẋ_m, ẏ_m, ω)
  Vec2 world_velocity = Vec2::Zero();                          ///< (ẋ, ẏ)
  Eigen::Vector3d command = Eigen::Vector3d::Zero();           ///< applied (vx, vy, ω), before saturation
  Eigen::Vector3d wheel_commanded = Eigen::Vector3d::Zero();   ///< after saturation at q̇_m
  Eigen::Vector3d wheel_actual = Eigen::Vector3d::Zero();
  Eigen::Vector3d motor_torques = Eigen::Vector3d::Zero();     ///< [N·m], dynamic plant only
  CommandSource source = CommandSource::kStopped;
  bool holds_ball = false;
};

/// The ball at the end of a tick.
struct BallTruth {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  std::optional<RobotKey> held_by;     ///< the robot whose dribbler holds it
  std::optional<RobotKey> last_touch;  ///< the robot that touched it last (any contact)
};

/// One obstacle at the end of a tick.
struct ObstacleTruth {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double radius = 0.0;
};

enum class EventKind {
  kGoal,       ///< the ball wholly crossed a goal line between the posts
  kBallOut,    ///< the ball wholly left the field elsewhere
  kKick,       ///< a robot kicked the ball
  kCollision,  ///< a robot started touching another robot, an obstacle or a wall/goal frame
};

enum class CollisionKind { kNone, kRobotRobot, kRobotObstacle, kRobotWall };

/// Something that happened during a tick. Fields that do not apply to a kind keep their
/// defaults.
struct FieldEvent {
  EventKind kind = EventKind::kCollision;
  double time = 0.0;                     ///< simulated time of the substep it happened in [s]
  Vec2 position = Vec2::Zero();          ///< ball centre (goal, out, kick) or contact point
  std::optional<RobotKey> robot;         ///< kicker (kick), first robot (collision)
  std::optional<RobotKey> last_touch;    ///< goal, out: robot that touched the ball last
  int goal_side = 0;                     ///< goal: +1 the goal at +x, −1 the one at −x
  int kick_strength = 0;                 ///< kick
  double kick_speed = 0.0;               ///< kick: ball speed relative to the robot [m/s]
  CollisionKind collision = CollisionKind::kNone;
  std::optional<RobotKey> other_robot;   ///< robot-robot collision
  int obstacle = -1;                     ///< robot-obstacle collision: obstacle index
};

/// Everything one tick produced. Robots, sensing and obstacles are in configuration order.
struct TickResult {
  std::uint64_t tick = 0;  ///< ticks completed; the state is at time tick · tick_s
  double time = 0.0;       ///< [s]
  std::vector<RobotTruth> robots;
  BallTruth ball;
  std::vector<ObstacleTruth> obstacles;
  std::vector<FieldEvent> events;
  std::vector<RobotSensing> sensing;
  CommandCounters commands;  ///< totals of the commands step() was given, by status
};

}  // namespace omni::field_sim

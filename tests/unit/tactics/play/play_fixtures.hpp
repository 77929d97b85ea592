#pragma once
// Message builders and a closed loop for the play-mode tests, on ../tactics_test_support.hpp.

#include <cstdint>
#include <vector>

#include "../robot_plant.hpp"
#include "../tactics_test_support.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "msg/referee.h"
#include "msg/team_mate.h"
#include "msg/world_model.h"
#include "tactics/play/play_params.hpp"

namespace omni::tactics::play::testing {

using test_support::driveOf;
using test_support::kTick;

inline msg::Vec2 vec(double x, double y) {
  msg::Vec2 v;
  v.x(x);
  v.y(y);
  return v;
}

struct Obstacle {
  double x, y, r;
};

inline msg::WorldModel world(std::int64_t stamp_ns, const core::Pose2& pose, int team, int robot,
                             const Vec2* ball = nullptr, const Vec2& ball_velocity = Vec2::Zero(),
                             const std::vector<Obstacle>& obstacles = {}) {
  msg::WorldModel w = test_support::worldAt(stamp_ns, pose, team, robot);
  if (ball) {
    msg::BallEstimate& b = w.ball();
    b.valid(true);
    b.position(vec(ball->x(), ball->y()));
    b.velocity(vec(ball_velocity.x(), ball_velocity.y()));
    b.confidence(0.9);
  }
  for (const Obstacle& o : obstacles) {
    msg::ObstacleEstimate e;
    e.position(vec(o.x, o.y));
    e.velocity(vec(0.0, 0.0));
    e.radius(o.r);
    e.confidence(0.8);
    w.obstacles().push_back(e);
  }
  return w;
}

inline msg::RefereeState referee(msg::RefereeCommand command, std::uint8_t target,
                                 std::uint32_t counter, bool connected = true) {
  msg::RefereeState s;
  s.stamp_ns(1'700'000'000'000'000'000 + counter);
  s.stage(msg::STAGE_FIRST_HALF);
  s.last_command(command);
  s.command_target_team(target);
  s.set_piece_owner(target);
  s.command_counter(counter);
  s.connected(connected);
  return s;
}

inline msg::TeamMateState mate(int team, int robot, std::int64_t stamp_ns, const core::Pose2& pose,
                               msg::Role role = msg::ROLE_NONE) {
  msg::TeamMateState m;
  m.team(static_cast<std::uint8_t>(team));
  m.robot(static_cast<std::uint8_t>(robot));
  m.stamp_ns(stamp_ns);
  msg::Pose2D q;
  q.x(pose.x);
  q.y(pose.y);
  q.theta(pose.theta);
  m.pose(q);
  m.ball().valid(false);
  m.role(role);
  m.intention(msg::INTENTION_IDLE);
  m.target(vec(pose.x, pose.y));
  return m;
}

inline PlayParams params(int team, int robot) {
  PlayParams p;
  p.team = team;
  p.robot = robot;
  p.goalkeeper_id = 1;
  p.geometry = robot == 1 ? core::RobotGeometry::goalkeeper() : core::RobotGeometry::fieldPlayer();
  return p;
}

inline double speedOf(const msg::DriveCommand& d) { return std::hypot(d.vx(), d.vy()); }

inline bool withinWheelLimit(const msg::DriveCommand& d, const core::RobotGeometry& g) {
  const Eigen::Vector3d v(d.vx(), d.vy(), d.omega());
  if (!v.allFinite()) return false;
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(g, v);
  return (wheels.array().abs() <= g.max_wheel_speed + 1e-9).all();
}

}  // namespace omni::tactics::play::testing

#pragma once
// One cycle's picture of the game as the behaviours read it: the own pose and rate, the ball,
// the obstacles and the team mates, in core's types. Built by Player from validated messages
// (world/model, team/mates); never from ground truth.

#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/pose2.hpp"
#include "msg/team_mate.h"
#include "tactics/play/play_params.hpp"

namespace omni::tactics::play {

struct BallView {
  bool valid = false;
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double confidence = 0.0;
};

struct ObstacleView {
  Vec2 position = Vec2::Zero();
  double radius = 0.25;
};

struct MateView {
  int robot = 0;
  core::Pose2 pose{};
  BallView ball{};
  msg::Role role = msg::ROLE_NONE;
  std::int64_t stamp_ns = 0;
};

struct Situation {
  std::int64_t stamp_ns = 0;
  double dt = 0.0;             ///< since the previous cycle [s], at most 0.1
  core::Pose2 pose{};
  double measured_omega = 0.0; ///< heading difference over dt [rad/s]
  BallView ball{};             ///< the own estimate, or a team mate's when the own is invalid
  bool ball_seen_by_self = false;
  std::vector<ObstacleView> obstacles;
  std::vector<MateView> mates;  ///< fresh team mates only (not the own robot)
  Side side{};

  /// The ball in the robot frame (valid ball only).
  Vec2 ballLocal() const { return pose.toLocal(ball.position); }
  /// The team mate `robot`, if fresh.
  const MateView* mate(int robot) const {
    for (const MateView& m : mates) {
      if (m.robot == robot) return &m;
    }
    return nullptr;
  }
};

/// The ball everyone on the team agrees on: the most confident valid estimate among the own
/// and the mates' (ties: the lower robot number); nothing when no one sees it.
std::optional<BallView> teamBall(const BallView& own, int own_robot,
                                 const std::vector<MateView>& mates);

}  // namespace omni::tactics::play

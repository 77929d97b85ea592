#pragma once
// What the simulated sensors of one robot report for one tick: vision features in the robot
// frame (as the image processor would publish them) and wheel feedback (as the TMC200 board
// would). Every feature also carries its origin, a ground-truth label for experiment tools and
// tests; a DDS binding must not forward it to the robot.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "field_sim/drive_command.hpp"

namespace omni::field_sim {

using core::Vec2;

/// Where a reported feature came from (ground truth only).
enum class FeatureOrigin { kBall, kRobot, kObstacle, kFieldLine, kFalsePositive };

/// A ball seen in the image, on the floor, robot frame.
struct BallFeature {
  Vec2 position;      ///< [m]
  double confidence;  ///< 0..1
  FeatureOrigin origin;
};

/// An obstacle seen in the image: its point nearest to the robot, robot frame.
struct ObstacleFeature {
  Vec2 position;      ///< [m]
  double width;       ///< apparent width [m]
  double confidence;  ///< 0..1
  FeatureOrigin origin;
  int source = -1;    ///< index into the truth's robots (kRobot) or obstacles (kObstacle)
};

/// A point on a white field line, robot frame.
struct LinePointFeature {
  Vec2 position;      ///< [m]
  double confidence;  ///< 0..1
  FeatureOrigin origin;
};

/// Wheel feedback over one tick, board channel order (q̇1, q̇2, q̇3).
struct WheelFeedback {
  Eigen::Vector3d speeds = Eigen::Vector3d::Zero();          ///< actual + noise [m/s], end of tick
  std::array<std::int32_t, 3> encoder_increments{0, 0, 0};   ///< counts during the tick
  std::array<std::int64_t, 3> encoder_counts{0, 0, 0};       ///< counts since the start
};

/// One robot's sensor output for one tick.
struct RobotSensing {
  RobotKey robot;
  std::uint64_t tick = 0;
  std::vector<BallFeature> balls;
  std::vector<ObstacleFeature> obstacles;
  std::vector<LinePointFeature> line_points;
  WheelFeedback wheels;
};

}  // namespace omni::field_sim

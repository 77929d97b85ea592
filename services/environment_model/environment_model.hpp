#pragma once
// environment_model: the robot's picture of the world, vision/features + robot/odometry →
// world/model.
//
// - Own pose: dead reckoning of the odometry increments from a configured start pose, with a
//   covariance growing with the travelled distance (OdometryIntegrator, where the model is
//   written down). Vision localization from the line points is a later issue.
// - Ball: BallModel (core's BallTracker, H∞ or Kalman) in the world frame. Each frame's ball
//   candidates are transformed from the robot frame with the pose at the frame's stamp.
//   H∞ existence-condition violations are counted in health as "hinf_condition_violations"
//   (one per axis filter and update, as the filters count them); frames whose candidates were
//   all outside the gate as "ball_gated_out", re-acquired tracks as "ball_track_restarts",
//   tracks reset because the filter diverged (ball_model.hpp) as "ball_track_resets".
// - Obstacles: the frame's obstacle candidates in the world frame, no tracking: the
//   candidate is the obstacle's point nearest to the robot, so the estimate's centre lies
//   radius = width / 2 further along the line of sight; velocity 0, the candidate's
//   confidence; at most max_obstacles (the most confident).
//
// Publishing and ordering: one WorldModel per valid vision frame, stamped with the frame's
// stamp — the camera paces the chain (DESIGN §4), in lockstep once per tick
// (services/README.md: world/model k follows the features of tick k; the odometry of tick k
// comes only with the board's answer to the drive command of tick k). The pose in it, and the
// pose that puts the frame's candidates into the world frame, is the odometry pose at the
// frame's stamp: interpolated when odometry covers the stamp, extrapolated by the latest
// increment's rate when the frame is newer than the latest odometry (at most 100 ms), the
// start pose before any odometry (OdometryIntegrator::estimateAt). Odometry only updates the
// pose; it produces no world model. (Publishing one world model per odometry message instead
// would make world model k wait for odometry k, which robot_server publishes when the board
// answers drive command k, which tactics sends for world model k: a cycle that only the
// lockstep timeout breaks. Measured in field_sim: a third of the ticks timed out.)
//
// Validation (dropped and counted, the state unchanged): messages of another robot, features
// failing vision::checkFeatures, odometry with a non-finite increment or wheel speed, an
// interval outside [0, 1 s], an increment faster than kMaxSpeed / kMaxTurnRate over its
// interval (so an interval of 0 carries no motion) or turning by more than π, odometry whose
// stamp is older than the previous one, or equal with a nonzero interval, are invalid;
// features not newer than the previous frame, or older than the odometry history, are dropped
// as stale. Gaps in the odometry seq are counted as "odometry_lost" (their increments are
// missing from the pose).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "environment_model/ball_model.hpp"
#include "environment_model/odometry_integrator.hpp"
#include "frame/health_stats.hpp"
#include "msg/odometry.h"
#include "msg/vision_features.h"
#include "msg/world_model.h"

namespace omni::environment_model {

inline constexpr std::string_view kHinfConditionViolations = "hinf_condition_violations";
inline constexpr std::string_view kOdometryLost = "odometry_lost";
inline constexpr std::string_view kBallGatedOut = "ball_gated_out";
inline constexpr std::string_view kBallTrackRestarts = "ball_track_restarts";
inline constexpr std::string_view kBallTrackResets = "ball_track_resets";

/// Plausibility bounds of an odometry increment (the robots reach about 2.2 m/s and
/// 1.9 m/s / 0.195 m ≈ 9.7 rad/s; the bounds leave a wide margin for noise).
inline constexpr double kMaxSpeed = 10.0;     ///< [m/s]
inline constexpr double kMaxTurnRate = 50.0;  ///< [rad/s]
inline constexpr std::int64_t kMaxIntervalNs = 1'000'000'000;

struct EnvironmentModelParams {
  int team = 0;
  int robot = 1;
  core::Pose2 start_pose{};
  OdometryNoise odometry_noise{};
  BallModelParams ball{};
  std::size_t max_obstacles = 10;
};

struct EnvironmentModelResult {
  std::optional<msg::WorldModel> world;  ///< to publish on world/model
  std::optional<std::string> rejected;   ///< why the input was dropped (for the log)
};

class EnvironmentModel {
 public:
  /// Counts into `health`, which must outlive the model. Throws std::invalid_argument for
  /// invalid parameters (team, robot, start pose, noise, ball model).
  EnvironmentModel(const EnvironmentModelParams& params, frame::HealthStats& health);

  /// A vision/features frame: applies it and returns the world model at its stamp.
  EnvironmentModelResult step(const msg::VisionFeatures& features);
  /// A robot/odometry message: integrates it; never produces a world model.
  EnvironmentModelResult step(const msg::Odometry& odometry);

  const OdometryIntegrator& odometry() const { return odometry_; }

 private:
  std::optional<std::string> checkOdometry(const msg::Odometry& odometry) const;
  std::vector<msg::ObstacleEstimate> obstacles(const msg::VisionFeatures& features,
                                               const core::Pose2& pose) const;
  msg::WorldModel worldModel(std::int64_t stamp_ns, const PoseEstimate& pose,
                             std::vector<msg::ObstacleEstimate> obstacles) const;
  EnvironmentModelResult reject(std::string_view counter, std::string why);

  EnvironmentModelParams params_;
  frame::HealthStats& health_;
  OdometryIntegrator odometry_;
  BallModel ball_;
  std::size_t counted_violations_ = 0;
  std::optional<std::uint32_t> last_odometry_seq_;
  std::optional<std::int64_t> last_features_ns_;
};

}  // namespace omni::environment_model

#pragma once
// What the tactics and the play-mode unit tests share: the 20 ms cycle, the pose-only world
// model, the lockstep chain's messages (tick k's frame, the board's odometry), a command
// (ẋ_m, ẏ_m, ω) as a drive command, and the tactics section's configuration from defaults.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose2.hpp"
#include "frame/cli.hpp"
#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "msg/drive_command.h"
#include "msg/odometry.h"
#include "msg/vision_features.h"
#include "msg/world_model.h"
#include "tactics/tactics_config.hpp"

namespace omni::tactics::test_support {

inline constexpr std::int64_t kTick = 20'000'000;

/// A world model with only the pose (zero covariance): no ball, no obstacles.
inline msg::WorldModel worldAt(std::int64_t stamp_ns, const core::Pose2& pose, int team = 0,
                               int robot = 5) {
  msg::WorldModel w;
  w.team(static_cast<std::uint8_t>(team));
  w.robot(static_cast<std::uint8_t>(robot));
  w.stamp_ns(stamp_ns);
  msg::PoseWithCovariance p;
  msg::Pose2D q;
  q.x(pose.x);
  q.y(pose.y);
  q.theta(pose.theta);
  p.pose(q);
  p.covariance().fill(0.0);
  w.pose(p);
  w.ball().valid(false);
  return w;
}

/// Tick k's camera frame without features, as the lockstep chain feeds the environment model.
inline msg::VisionFeatures frameAt(int robot, std::int64_t k) {
  msg::VisionFeatures frame;
  frame.robot(static_cast<std::uint8_t>(robot));
  frame.stamp_ns(k * kTick);
  return frame;
}

/// The board's answer to drive k: the odometry (seq k) of the motion `before` → `after` up to
/// tick k, over no interval at tick 0.
inline msg::Odometry odometryAt(int robot, std::int64_t k, const core::Pose2& before,
                                const core::Pose2& after) {
  const core::Pose2 increment = before.inverse().compose(after);
  msg::Odometry odometry;
  odometry.robot(static_cast<std::uint8_t>(robot));
  odometry.seq(static_cast<std::uint32_t>(k));
  odometry.stamp_ns(k * kTick);
  odometry.interval_ns(k == 0 ? 0 : kTick);
  msg::Pose2D d;
  d.x(increment.x);
  d.y(increment.y);
  d.theta(increment.theta);
  odometry.increment(d);
  return odometry;
}

/// The robot-frame velocity (ẋ_m, ẏ_m, ω) as a drive command, for the plant.
inline msg::DriveCommand driveOf(const Eigen::Vector3d& velocity) {
  msg::DriveCommand d;
  d.vx(velocity.x());
  d.vy(velocity.y());
  d.omega(velocity.z());
  return d;
}

/// tactics' service spec with its configuration section.
inline frame::ServiceSpec tacticsSpec() {
  frame::ServiceSpec s("tactics", "test");
  s.declare_config = declareConfig;
  return s;
}

/// tactics' configuration from the defaults for `robot`, with `overrides`.
inline frame::Config tacticsConfig(const std::string& robot,
                                   const std::vector<frame::ConfigOverride>& overrides) {
  std::vector<frame::ConfigOverride> all{{"robot", robot}};
  all.insert(all.end(), overrides.begin(), overrides.end());
  return frame::serviceSchema(tacticsSpec()).defaults(all);
}

/// The follower's parameters from the defaults for robot 4, with `overrides`.
inline TacticsParams tacticsParams(const std::vector<frame::ConfigOverride>& overrides) {
  const frame::Config c = tacticsConfig("4", overrides);
  return paramsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
}

}  // namespace omni::tactics::test_support

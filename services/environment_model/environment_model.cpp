#include "environment_model/environment_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "image_processor/feature_checks.hpp"

namespace omni::environment_model {
namespace {

core::Vec2 toCore(const msg::Vec2& v) { return {v.x(), v.y()}; }

msg::Vec2 toMsg(const core::Vec2& v) {
  msg::Vec2 m;
  m.x(v.x());
  m.y(v.y());
  return m;
}

double seconds(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }

}  // namespace

EnvironmentModel::EnvironmentModel(const EnvironmentModelParams& params, frame::HealthStats& health)
    : params_(params),
      health_(health),
      odometry_(params.start_pose, params.odometry_noise),
      ball_(params.ball) {
  if (params.team < 0 || params.team > 1) {
    throw std::invalid_argument("EnvironmentModel: team must be 0 or 1");
  }
  if (params.robot < 1 || params.robot > 8) {
    throw std::invalid_argument("EnvironmentModel: robot must be in 1..8");
  }
}

EnvironmentModelResult EnvironmentModel::reject(std::string_view counter, std::string why) {
  health_.count(counter);
  EnvironmentModelResult result;
  result.rejected = std::move(why);
  return result;
}

EnvironmentModelResult EnvironmentModel::step(const msg::VisionFeatures& features) {
  if (features.robot() != params_.robot) {
    return reject(frame::kInvalidMessages, "features of robot " + std::to_string(features.robot()));
  }
  if (const auto problem = vision::checkFeatures(features)) {
    return reject(frame::kInvalidMessages, "invalid features: " + *problem);
  }
  if (last_features_ns_ && features.stamp_ns() <= *last_features_ns_) {
    return reject(frame::kDroppedMessages,
                  "stale features stamped " + std::to_string(features.stamp_ns()) + " ns");
  }
  const std::optional<PoseEstimate> pose = odometry_.estimateAt(features.stamp_ns());
  if (!pose) {
    return reject(frame::kDroppedMessages, "features stamped " +
                                               std::to_string(features.stamp_ns()) +
                                               " ns are older than the odometry history");
  }
  last_features_ns_ = features.stamp_ns();

  std::vector<WorldBallCandidate> balls;
  balls.reserve(features.balls().size());
  for (const msg::BallCandidate& b : features.balls()) {
    balls.push_back({pose->pose.toParent(toCore(b.position())), b.confidence()});
  }
  switch (ball_.measure(balls, features.stamp_ns())) {
    case BallUpdate::kGatedOut:
      health_.count(kBallGatedOut);
      break;
    case BallUpdate::kRestarted:
      health_.count(kBallTrackRestarts);
      break;
    case BallUpdate::kReset:
      health_.count(kBallTrackResets);
      break;
    case BallUpdate::kUpdated:
    case BallUpdate::kNoCandidate:
    case BallUpdate::kStale:
      break;
  }
  const std::size_t violations = ball_.conditionViolations();
  if (violations > counted_violations_) {
    health_.count(kHinfConditionViolations, violations - counted_violations_);
    counted_violations_ = violations;
  }

  EnvironmentModelResult result;
  result.world = worldModel(features.stamp_ns(), *pose, obstacles(features, pose->pose));
  return result;
}

std::optional<std::string> EnvironmentModel::checkOdometry(const msg::Odometry& o) const {
  if (o.robot() != params_.robot) return "odometry of robot " + std::to_string(o.robot());
  const msg::Pose2D& d = o.increment();
  if (!(std::isfinite(d.x()) && std::isfinite(d.y()) && std::isfinite(d.theta()))) {
    return std::string("odometry increment not finite");
  }
  for (const double w : o.wheel_speeds()) {
    if (!std::isfinite(w)) return std::string("odometry wheel speed not finite");
  }
  if (o.interval_ns() < 0 || o.interval_ns() > kMaxIntervalNs) {
    return "odometry interval " + std::to_string(o.interval_ns()) + " ns outside [0, 1 s]";
  }
  const double dt = seconds(o.interval_ns());
  if (std::hypot(d.x(), d.y()) > kMaxSpeed * dt || std::abs(d.theta()) > kMaxTurnRate * dt ||
      std::abs(d.theta()) > std::numbers::pi) {
    return std::string("odometry increment implausibly large for its interval");
  }
  if (const auto last = odometry_.stamp();
      last && (o.stamp_ns() < *last || (o.stamp_ns() == *last && o.interval_ns() != 0))) {
    return "odometry stamp " + std::to_string(o.stamp_ns()) + " ns not after " +
           std::to_string(*last) + " ns";
  }
  return std::nullopt;
}

EnvironmentModelResult EnvironmentModel::step(const msg::Odometry& odometry) {
  if (const auto problem = checkOdometry(odometry)) {
    return reject(frame::kInvalidMessages, *problem);
  }
  if (last_odometry_seq_) {
    // Messages skipped since the previous one (mod 2^32); a repeated or older seq is no gap.
    const std::uint32_t missing = odometry.seq() - *last_odometry_seq_ - 1U;
    if (missing != 0U && missing < 0x8000'0000U) health_.count(kOdometryLost, missing);
  }
  last_odometry_seq_ = odometry.seq();
  const msg::Pose2D& d = odometry.increment();
  odometry_.integrate({d.x(), d.y(), d.theta()}, odometry.stamp_ns(), odometry.interval_ns());
  return {};
}

std::vector<msg::ObstacleEstimate> EnvironmentModel::obstacles(const msg::VisionFeatures& features,
                                                               const core::Pose2& pose) const {
  std::vector<msg::ObstacleCandidate> candidates = features.obstacles();
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const msg::ObstacleCandidate& a, const msg::ObstacleCandidate& b) {
                     return a.confidence() > b.confidence();
                   });
  if (candidates.size() > params_.max_obstacles) candidates.resize(params_.max_obstacles);
  std::vector<msg::ObstacleEstimate> out;
  out.reserve(candidates.size());
  for (const msg::ObstacleCandidate& c : candidates) {
    const core::Vec2 nearest = toCore(c.position());
    const double radius = 0.5 * c.width();
    const double range = nearest.norm();
    const core::Vec2 centre =
        range > 0.0 ? core::Vec2(nearest * ((range + radius) / range)) : nearest;
    msg::ObstacleEstimate e;
    e.position(toMsg(pose.toParent(centre)));
    e.velocity(msg::Vec2{});
    e.radius(radius);
    e.confidence(c.confidence());
    out.push_back(std::move(e));
  }
  return out;
}

msg::WorldModel EnvironmentModel::worldModel(std::int64_t stamp_ns, const PoseEstimate& estimate,
                                             std::vector<msg::ObstacleEstimate> obstacles) const {
  msg::WorldModel w;
  w.team(static_cast<std::uint8_t>(params_.team));
  w.robot(static_cast<std::uint8_t>(params_.robot));
  w.stamp_ns(stamp_ns);
  msg::PoseWithCovariance pose;
  msg::Pose2D p;
  p.x(estimate.pose.x);
  p.y(estimate.pose.y);
  p.theta(estimate.pose.theta);
  pose.pose(p);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      pose.covariance()[static_cast<std::size_t>(3 * r + c)] = estimate.covariance(r, c);
    }
  }
  w.pose(pose);
  w.ball(ball_.estimate(stamp_ns));
  w.obstacles(std::move(obstacles));
  return w;
}

}  // namespace omni::environment_model

#include "environment_model/odometry_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace omni::environment_model {
namespace {

bool nonNegative(double k) { return std::isfinite(k) && k >= 0.0; }

}  // namespace

OdometryIntegrator::OdometryIntegrator(const core::Pose2& start, const OdometryNoise& noise)
    : pose_{start.x, start.y, core::wrapAngle(start.theta)}, noise_(noise) {
  if (!(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.theta))) {
    throw std::invalid_argument("OdometryIntegrator: start pose must be finite");
  }
  if (!(nonNegative(noise.translation) && nonNegative(noise.rotation) &&
        nonNegative(noise.rotation_per_metre))) {
    throw std::invalid_argument("OdometryIntegrator: noise factors must be finite and >= 0");
  }
}

Eigen::Matrix3d OdometryIntegrator::propagate(const core::Pose2& pose, const Eigen::Matrix3d& sigma,
                                              const core::Pose2& increment) const {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double dx = increment.x;
  const double dy = increment.y;
  const double d = std::hypot(dx, dy);

  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -(s * dx + c * dy);
  f(1, 2) = c * dx - s * dy;
  Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
  g(0, 0) = c;
  g(0, 1) = -s;
  g(1, 0) = s;
  g(1, 1) = c;
  const Eigen::Vector3d q(
      noise_.translation * d, noise_.translation * d,
      noise_.rotation * std::abs(increment.theta) + noise_.rotation_per_metre * d);
  const Eigen::Matrix3d out = f * sigma * f.transpose() + g * q.asDiagonal() * g.transpose();
  return 0.5 * (out + out.transpose());  // exactly symmetric
}

void OdometryIntegrator::integrate(const core::Pose2& increment, std::int64_t stamp_ns,
                                   std::int64_t interval_ns) {
  if (history_.empty()) history_.emplace_back(stamp_ns - interval_ns, pose_);
  if (interval_ns <= 0) return;  // no motion; the history already holds this time

  covariance_ = propagate(pose_, covariance_, increment);
  pose_ = pose_.compose(increment);
  pose_.theta = core::wrapAngle(pose_.theta);
  last_rate_ = {increment, interval_ns};

  history_.emplace_back(stamp_ns, pose_);
  while (history_.size() > kHistory) history_.pop_front();
}

std::optional<std::int64_t> OdometryIntegrator::stamp() const {
  if (history_.empty()) return std::nullopt;
  return history_.back().first;
}

std::optional<PoseEstimate> OdometryIntegrator::estimateAt(std::int64_t stamp_ns) const {
  if (history_.empty()) return PoseEstimate{pose_, covariance_};
  const std::int64_t latest = history_.back().first;
  if (stamp_ns >= latest) {
    if (!last_rate_ || stamp_ns == latest) return PoseEstimate{pose_, covariance_};
    const auto& [rate_increment, interval] = *last_rate_;
    const double f = static_cast<double>(std::min(stamp_ns - latest, kMaxExtrapolationNs)) /
                     static_cast<double>(interval);
    const core::Pose2 ahead{f * rate_increment.x, f * rate_increment.y, f * rate_increment.theta};
    core::Pose2 pose = pose_.compose(ahead);
    pose.theta = core::wrapAngle(pose.theta);
    return PoseEstimate{pose, propagate(pose_, covariance_, ahead)};
  }
  if (stamp_ns < history_.front().first) return std::nullopt;
  for (std::size_t i = history_.size() - 1; i > 0; --i) {
    const auto& [t1, p1] = history_[i];
    const auto& [t0, p0] = history_[i - 1];
    if (stamp_ns >= t0 && stamp_ns < t1) {
      const double a = static_cast<double>(stamp_ns - t0) / static_cast<double>(t1 - t0);
      return PoseEstimate{
          core::Pose2{p0.x + a * (p1.x - p0.x), p0.y + a * (p1.y - p0.y),
                      core::wrapAngle(p0.theta + a * core::angleDiff(p1.theta, p0.theta))},
          covariance_};
    }
  }
  return PoseEstimate{history_.front().second, covariance_};  // single entry, stamp_ns equal
}

}  // namespace omni::environment_model

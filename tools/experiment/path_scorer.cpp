#include "path_scorer.hpp"

namespace omni::tools {

PathScorer::PathScorer(std::shared_ptr<const core::Path> path, bool dynamic_orientation,
                       double speed, double constant_orientation, double max_wheel_speed)
    : path_(std::move(path)), dynamic_(dynamic_orientation), speed_(speed),
      constant_(constant_orientation), max_wheel_(max_wheel_speed) {}

ScoredTick PathScorer::add(double time, const core::Pose2& pose, const Eigen::Vector3d& actual,
                           const Eigen::Vector3d& commanded) {
  ScoredTick t;
  t.time = time;
  t.pose = pose;
  const core::PathProjection q = path_->project(pose.position(), hint_);
  hint_ = q.point.s;
  t.distance_error = q.signed_distance;
  const double desired =
      dynamic_ ? law_.evaluate(*path_, q.point.s, speed_, speed_).angle : constant_;
  t.orientation_error = core::angleDiff(desired, pose.theta);
  t.wheels = actual;
  // A set point at the limit means the allocation (robot_server) had to cut the command.
  t.saturated = commanded.cwiseAbs().maxCoeff() >= max_wheel_ - 1e-3;
  metrics_.add(t.distance_error, t.orientation_error, actual.cwiseAbs().maxCoeff(), t.saturated);
  return t;
}

}  // namespace omni::tools

#pragma once
// Scores a path-following run from the simulator's ground truth: per tick the true distance to
// the path (orthogonal projection), the orientation error against the desired orientation
// (constant, or (4.29) at the projection), the wheel speeds and whether the wheel limit was hit.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/control/desired_orientation.hpp"
#include "core/geometry/pose2.hpp"
#include "core/paths/path.hpp"
#include "eval/path_metrics.hpp"

namespace omni::tools {

struct ScoredTick {
  double time = 0.0;
  core::Pose2 pose;
  double distance_error = 0.0;
  double orientation_error = 0.0;
  Eigen::Vector3d wheels = Eigen::Vector3d::Zero();  ///< actual wheel speeds
  bool saturated = false;
};

class PathScorer {
 public:
  /// `dynamic_orientation`: θ_d = θ_P + 0.9·c·v_d² at the projection (4.29); else θ_d = constant.
  PathScorer(std::shared_ptr<const core::Path> path, bool dynamic_orientation, double speed,
             double constant_orientation = 0.0, double max_wheel_speed = 1.9);

  /// One tick of ground truth; `commanded_wheels` are the set points after the wheel limit.
  ScoredTick add(double time, const core::Pose2& pose, const Eigen::Vector3d& actual_wheels,
                 const Eigen::Vector3d& commanded_wheels);

  const eval::PathMetrics& metrics() const { return metrics_; }

 private:
  std::shared_ptr<const core::Path> path_;
  bool dynamic_;
  double speed_;
  double constant_;
  double max_wheel_;
  core::CurvatureOrientation law_;
  std::optional<double> hint_;
  eval::PathMetrics metrics_;
};

}  // namespace omni::tools

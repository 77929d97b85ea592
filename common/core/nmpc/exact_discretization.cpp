#include "core/nmpc/exact_discretization.hpp"

namespace omni::core {

Pose2 exactPoseStep(const Pose2& pose, const Eigen::Vector3d& v, double tau) {
  Pose2 p = pose;
  exactPoseStep(p.x, p.y, p.theta, v.x(), v.y(), v.z(), v.z(), tau);
  return p;
}

}  // namespace omni::core

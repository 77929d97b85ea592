#include "tmc200/odometry.hpp"

#include <cmath>

namespace omni::hw::tmc200 {

core::Pose2 poseIncrement(const Eigen::Vector3d& v, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !v.allFinite()) return core::Pose2{};
  const double dtheta = v(2) * dt;
  // sin(a)/a and (1 − cos a)/a, by series near 0 where the quotients lose precision.
  double s, c;
  if (std::abs(dtheta) < 1e-6) {
    s = 1.0 - dtheta * dtheta / 6.0;
    c = dtheta / 2.0;
  } else {
    s = std::sin(dtheta) / dtheta;
    c = (1.0 - std::cos(dtheta)) / dtheta;
  }
  const double dx = v(0) * dt, dy = v(1) * dt;
  return core::Pose2{s * dx - c * dy, c * dx + s * dy, core::wrapAngle(dtheta)};
}

core::Pose2 wheelOdometryIncrement(const core::RobotGeometry& geometry,
                                   const Eigen::Vector3d& wheel_speeds, double dt) {
  return poseIncrement(core::forwardKinematicsRobot(geometry, wheel_speeds), dt);
}

}  // namespace omni::hw::tmc200

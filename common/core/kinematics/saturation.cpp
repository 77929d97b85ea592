#include "core/kinematics/saturation.hpp"

#include <algorithm>
#include <cmath>

#include "core/kinematics/actuator.hpp"

namespace omni::core {
namespace {

AllocatedCommand translationPriority(const RobotGeometry& g, const Eigen::Vector3d& desired) {
  const Eigen::Vector2d v = desired.head<2>();
  const OmegaBounds b = omegaBoundsForTranslation(g, v);
  if (!b.empty()) return {{v.x(), v.y(), std::clamp(desired.z(), b.lower, b.upper)}, false, false};
  // The translation alone saturates: its top speed along φ at ω = 0, no rotation. Some
  // rotation would allow a little more speed in most directions (maxTranslationSpeed), but a
  // robot that starts spinning to run faster is not what "translation first" asks for.
  const double vmax = maxTranslationSpeed(g, std::atan2(v.y(), v.x()), 0.0);
  const Eigen::Vector2d scaled = v * (vmax / v.norm());  // v ≠ 0: zero never saturates alone
  return {{scaled.x(), scaled.y(), 0.0}, false, true};
}

AllocatedCommand rotationPriority(const RobotGeometry& g, const Eigen::Vector3d& desired) {
  const double omega_max = g.max_wheel_speed / g.wheel_distance;
  if (std::abs(desired.z()) > omega_max) {
    return {{0.0, 0.0, std::copysign(omega_max, desired.z())}, false, true};
  }
  const Eigen::Vector2d v = desired.head<2>();
  const double speed = v.norm();
  const double vmax = maxTranslationSpeed(g, std::atan2(v.y(), v.x()), desired.z());
  const Eigen::Vector2d scaled = speed > vmax ? Eigen::Vector2d(v * (vmax / speed)) : v;
  return {{scaled.x(), scaled.y(), desired.z()}, false, false};
}

}  // namespace

// Translation priority bounds l_b, u_b of ch. 3.5.2 (between (3.28) and (3.29)).
OmegaBounds omegaBoundsForTranslation(const RobotGeometry& g, const Eigen::Vector2d& v_robot) {
  const Eigen::Vector3d t = inverseKinematicsRobot(g, {v_robot.x(), v_robot.y(), 0.0});
  const double q = g.max_wheel_speed;
  return {(-q - t.array()).maxCoeff() / g.wheel_distance,
          (q - t.array()).minCoeff() / g.wheel_distance};
}

AllocatedCommand allocateSaturation(const RobotGeometry& g, const Eigen::Vector3d& desired,
                                    MotionPriority priority) {
  if (!desired.allFinite()) return {Eigen::Vector3d::Zero(), true, true};
  if (wheelsWithinLimit(inverseKinematicsRobot(g, desired), g.max_wheel_speed)) {
    return {desired, false, false};
  }
  AllocatedCommand out = priority == MotionPriority::kTranslation
                             ? translationPriority(g, desired)
                             : rotationPriority(g, desired);
  out.saturated = out.velocity != desired;
  return out;
}

}  // namespace omni::core

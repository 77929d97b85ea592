#include "core/kinematics/three_wheel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/geometry/pose2.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("RobotGeometry: ") + what);
}

// Rolling directions β_i of the wheels in {M} (ERRATA's convention).
std::array<double, 3> rollingAngles(const RobotGeometry& g) {
  return {g.wheel_angle, kPi - g.wheel_angle, -kPi / 2};
}

// (3.2) as a 3×3 matrix: robot-frame velocity → world-frame velocity.
Eigen::Matrix3d robotToWorld(double theta) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return r;
}

}  // namespace

RobotGeometry::RobotGeometry(double wheel_distance_m, double wheel_angle_rad,
                             double max_wheel_speed_mps)
    : wheel_distance(wheel_distance_m), wheel_angle(wheel_angle_rad),
      max_wheel_speed(max_wheel_speed_mps) {
  // The negated comparisons also reject NaN.
  require(wheel_distance > 0.0 && wheel_distance <= 1.0,
          "wheel_distance must be in (0, 1] m");
  require(wheel_angle > 0.0 && wheel_angle < kPi / 2, "wheel_angle must be in (0, pi/2) rad");
  require(max_wheel_speed > 0.0 && max_wheel_speed <= 20.0,
          "max_wheel_speed must be in (0, 20] m/s");
}

RobotGeometry RobotGeometry::fieldPlayer() { return {0.195, kPi / 6, 1.9}; }

RobotGeometry RobotGeometry::goalkeeper() { return {0.21, kPi / 6, 1.9}; }

Eigen::Matrix3d robotInverseJacobian(const RobotGeometry& g) {
  const auto beta = rollingAngles(g);
  Eigen::Matrix3d j;
  for (int i = 0; i < 3; ++i) {
    j.row(i) << std::cos(beta[i]), std::sin(beta[i]), g.wheel_distance;
  }
  return j;
}

// (3.24) inverse kinematics: J(θ) = J_m · (3.2)⁻¹.
Eigen::Matrix3d worldInverseJacobian(const RobotGeometry& g, double theta) {
  return robotInverseJacobian(g) * robotToWorld(-theta);
}

// (3.3) forward kinematics at θ = 0, written as the closed-form inverse of J_m for any δ
// (solve rows 1−2, then 1+2−2·3, then row 3). At δ = 30° it is the printed (3.3):
// rows (q̇1 − q̇2)/√3, (q̇1 + q̇2 − 2q̇3)/3, (q̇1 + q̇2 + q̇3)/(3L_w). The printed 2/3 factors hold
// only for δ = 30°, so the general form is used.
Eigen::Matrix3d robotForwardJacobian(const RobotGeometry& g) {
  const double c = std::cos(g.wheel_angle);
  const double s = std::sin(g.wheel_angle);
  const double l = g.wheel_distance;
  Eigen::Matrix3d f;
  f << 1.0 / (2.0 * c), -1.0 / (2.0 * c), 0.0,
      1.0 / (2.0 * (1.0 + s)), 1.0 / (2.0 * (1.0 + s)), -1.0 / (1.0 + s),
      1.0 / (2.0 * l * (1.0 + s)), 1.0 / (2.0 * l * (1.0 + s)), s / (l * (1.0 + s));
  return f;
}

// (3.3) forward kinematics: J(θ)⁻¹ = (3.2) · J_m⁻¹.
Eigen::Matrix3d worldForwardJacobian(const RobotGeometry& g, double theta) {
  return robotToWorld(theta) * robotForwardJacobian(g);
}

Eigen::Vector3d inverseKinematicsRobot(const RobotGeometry& g, const Eigen::Vector3d& v_robot) {
  return robotInverseJacobian(g) * v_robot;
}

Eigen::Vector3d inverseKinematicsWorld(const RobotGeometry& g, const Eigen::Vector3d& v_world,
                                       double theta) {
  const Vec2 v = worldToRobotVelocity(v_world.head<2>(), theta);
  return inverseKinematicsRobot(g, {v.x(), v.y(), v_world.z()});
}

Eigen::Vector3d forwardKinematicsRobot(const RobotGeometry& g, const Eigen::Vector3d& wheel_speeds) {
  return robotForwardJacobian(g) * wheel_speeds;
}

Eigen::Vector3d forwardKinematicsWorld(const RobotGeometry& g, const Eigen::Vector3d& wheel_speeds,
                                       double theta) {
  const Eigen::Vector3d v = forwardKinematicsRobot(g, wheel_speeds);
  const Vec2 w = robotToWorldVelocity(v.head<2>(), theta);
  return {w.x(), w.y(), v.z()};
}

// (3.26–3.28) for fixed φ and ω: wheel i needs |v_d c_i + L_w ω| ≤ q̇_m with c_i = cos(φ − β_i).
// For v_d ≥ 0 and L_w|ω| ≤ q̇_m the binding side is the one where v_d c_i adds to L_w ω, so
// v_d ≤ (q̇_m − sign(c_i) L_w ω)/|c_i|. Some |c_i| ≥ κ > 0, so the minimum is finite.
double maxTranslationSpeed(const RobotGeometry& g, double phi, double omega) {
  const double rot = g.wheel_distance * omega;
  if (!(std::abs(rot) <= g.max_wheel_speed)) return 0.0;
  const auto beta = rollingAngles(g);
  double best = std::numeric_limits<double>::infinity();
  for (double b : beta) {
    const double c = std::cos(phi - b);
    if (c == 0.0) continue;  // this wheel only carries the rotation, already checked
    best = std::min(best, (g.max_wheel_speed - (c > 0.0 ? rot : -rot)) / std::abs(c));
  }
  return std::isfinite(best) ? std::max(best, 0.0) : 0.0;  // non-finite only for non-finite φ
}

// (3.32) with the sign ERRATA restores. κ = min_φ max_i |cos(φ − β_i)|: the minimum of this
// upper envelope lies where two of the |cos| curves cross (each alone has minima only at its
// zeros, where another curve is above it), i.e. at φ = (β_i + β_j)/2 + kπ/2.
double topTranslationSpeed(const RobotGeometry& g, double omega) {
  const auto beta = rollingAngles(g);
  double kappa = 1.0;
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      for (double offset : {0.0, kPi / 2}) {
        const double phi = 0.5 * (beta[i] + beta[j]) + offset;
        double worst = 0.0;
        for (double b : beta) worst = std::max(worst, std::abs(std::cos(phi - b)));
        kappa = std::min(kappa, worst);
      }
    }
  }
  const double margin = g.max_wheel_speed - g.wheel_distance * std::abs(omega);
  return margin > 0.0 ? margin / kappa : 0.0;
}

}  // namespace omni::core

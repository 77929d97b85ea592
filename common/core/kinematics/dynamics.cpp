#include "core/kinematics/dynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace omni::core {
namespace {

using State6 = Eigen::Matrix<double, 6, 1>;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("DynamicParameters: ") + what);
}

bool positive(double v) { return v > 0.0 && std::isfinite(v); }
bool nonNegative(double v) { return v >= 0.0 && std::isfinite(v); }

State6 pack(const RobotState& s) {
  State6 x;
  x << s.pose.x, s.pose.y, s.pose.theta, s.velocity;
  return x;
}

// Explicit RK4 of (3.2) (pose rate from the robot-frame velocity) plus a velocity rate.
template <typename Accel>
RobotState rk4(const RobotState& state, double dt, const Accel& accel) {
  if (!(dt > 0.0 && dt <= 1.0)) {
    throw std::invalid_argument("RobotDynamics: dt must be in (0, 1] s");
  }
  auto f = [&accel](const State6& x) {
    const Eigen::Vector3d v = x.tail<3>();
    const Vec2 world = robotToWorldVelocity(v.head<2>(), x(2));  // (3.2)
    State6 dx;
    dx << world, v.z(), accel(v);
    return dx;
  };
  const State6 x0 = pack(state);
  const State6 k1 = f(x0);
  const State6 k2 = f(x0 + 0.5 * dt * k1);
  const State6 k3 = f(x0 + 0.5 * dt * k2);
  const State6 k4 = f(x0 + dt * k3);
  const State6 x1 = x0 + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return {{x1(0), x1(1), wrapAngle(x1(2))}, x1.tail<3>()};
}

}  // namespace

DynamicParameters::DynamicParameters(double m, double i_v, double r, double i_w, double c,
                                     double k_f)
    : mass(m), yaw_inertia(i_v), wheel_radius(r), wheel_inertia(i_w), wheel_friction(c),
      drive_gain(k_f) {
  require(positive(mass), "mass must be positive and finite (kg)");
  require(positive(yaw_inertia), "yaw_inertia must be positive and finite (kg m^2)");
  require(positive(wheel_radius), "wheel_radius must be positive and finite (m)");
  require(nonNegative(wheel_inertia), "wheel_inertia must be non-negative and finite (kg m^2)");
  require(nonNegative(wheel_friction), "wheel_friction must be non-negative and finite (N m s/rad)");
  require(positive(drive_gain), "drive_gain must be positive and finite");
}

DynamicParameters DynamicParameters::attemptoDefaults() {
  const double m = 30.0;
  return {m, 0.5 * m * 0.25 * 0.25, 0.04, 1.2e-3, 0.005, 18.0 * 0.75};
}

// (3.11–3.13) wheel forces → body wrench, in ERRATA's convention: J_mᵀ D.
Eigen::Vector3d wrenchFromTraction(const RobotGeometry& g, const Eigen::Vector3d& traction) {
  return robotInverseJacobian(g).transpose() * traction;
}

// (3.8–3.10) Newton–Euler in the rotating robot frame.
Eigen::Vector3d rigidBodyAcceleration(double mass, double yaw_inertia,
                                      const Eigen::Vector3d& velocity,
                                      const Eigen::Vector3d& wrench) {
  const double omega = velocity.z();
  return {wrench.x() / mass + velocity.y() * omega, wrench.y() / mass - velocity.x() * omega,
          wrench.z() / yaw_inertia};
}

RobotDynamics::RobotDynamics(const RobotGeometry& geometry, const DynamicParameters& params)
    : geometry_(geometry), params_(params), jacobian_(robotInverseJacobian(geometry)) {
  const double r = params_.wheel_radius;
  const Eigen::Matrix3d body =
      Eigen::Vector3d(params_.mass, params_.mass, params_.yaw_inertia).asDiagonal();
  // Wheel inertia adds I_w/r² J_mᵀJ_m: the wheels must spin up with q̇ = J_m v.
  effective_mass_inverse_ =
      (body + params_.wheel_inertia / (r * r) * jacobian_.transpose() * jacobian_).inverse();
}

// (3.16–3.18) in matrix form: (3.9–3.13) with D from (3.14) and q̇ = J_m v, q̈ = J_m v̇.
Eigen::Vector3d RobotDynamics::acceleration(const Eigen::Vector3d& velocity,
                                            const Eigen::Vector3d& torques) const {
  const double r = params_.wheel_radius;
  const double m = params_.mass;
  const Eigen::Vector3d drive = params_.drive_gain / r * (jacobian_.transpose() * torques);
  const Eigen::Vector3d friction =
      params_.wheel_friction / (r * r) * (jacobian_.transpose() * (jacobian_ * velocity));
  const Eigen::Vector3d coriolis(m * velocity.y() * velocity.z(), -m * velocity.x() * velocity.z(),
                                 0.0);
  return effective_mass_inverse_ * (drive - friction + coriolis);
}

// (3.14) I_w θ̈_i + c θ̇_i = k_f u_i − r D_i with θ̇_i = q̇_i / r.
Eigen::Vector3d RobotDynamics::tractionForces(const Eigen::Vector3d& velocity,
                                              const Eigen::Vector3d& torques) const {
  const double r = params_.wheel_radius;
  const Eigen::Vector3d q_dot = jacobian_ * velocity;
  const Eigen::Vector3d q_ddot = jacobian_ * acceleration(velocity, torques);
  return (params_.drive_gain * torques - params_.wheel_friction / r * q_dot -
          params_.wheel_inertia / r * q_ddot) /
         r;
}

double RobotDynamics::kineticEnergy(const Eigen::Vector3d& velocity) const {
  const double r = params_.wheel_radius;
  return 0.5 * params_.mass * velocity.head<2>().squaredNorm() +
         0.5 * params_.yaw_inertia * velocity.z() * velocity.z() +
         0.5 * params_.wheel_inertia / (r * r) * (jacobian_ * velocity).squaredNorm();
}

RobotState RobotDynamics::step(const RobotState& state, const Eigen::Vector3d& torques,
                               double dt) const {
  return rk4(state, dt, [&](const Eigen::Vector3d& v) { return acceleration(v, torques); });
}

RobotState RobotDynamics::stepWithTraction(const RobotState& state,
                                           const Eigen::Vector3d& traction, double dt) const {
  const Eigen::Vector3d wrench = wrenchFromTraction(geometry_, traction);
  return rk4(state, dt, [&](const Eigen::Vector3d& v) {
    return rigidBodyAcceleration(params_.mass, params_.yaw_inertia, v, wrench);
  });
}

}  // namespace omni::core

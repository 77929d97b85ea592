#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/kinematics/dynamics.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
const RobotGeometry kField = RobotGeometry::fieldPlayer();
const DynamicParameters kParams = DynamicParameters::attemptoDefaults();

DynamicParameters withWheel(double inertia, double friction) {
  return {kParams.mass, kParams.yaw_inertia, kParams.wheel_radius, inertia, friction,
          kParams.drive_gain};
}

TEST(DynamicParameters, DefaultsAreThoseDocumented) {
  EXPECT_DOUBLE_EQ(kParams.mass, 30.0);
  EXPECT_NEAR(kParams.yaw_inertia, 0.9375, 1e-12);
  EXPECT_DOUBLE_EQ(kParams.wheel_radius, 0.04);  // 80 mm wheels (thesis ch. 2)
  EXPECT_DOUBLE_EQ(kParams.drive_gain, 13.5);
}

TEST(DynamicParameters, RejectsNonPhysicalValues) {
  EXPECT_THROW(DynamicParameters(0.0, 1.0, 0.04, 1e-3, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(DynamicParameters(30.0, -1.0, 0.04, 1e-3, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(DynamicParameters(30.0, 1.0, 0.0, 1e-3, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(DynamicParameters(30.0, 1.0, 0.04, -1e-3, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(DynamicParameters(30.0, 1.0, 0.04, 1e-3, std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(DynamicParameters(30.0, 1.0, 0.04, 1e-3, 0.0, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(DynamicParameters(30.0, 1.0, 0.04, 0.0, 0.0, 1.0));
}

TEST(Wrench, IsTheTransposeOfTheInverseKinematics) {
  // Virtual power: Σ D_i q̇_i = f·v for any forces and any motion, with q̇ = J_m v.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> d(-5.0, 5.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d traction(d(rng), d(rng), d(rng));
    const Eigen::Vector3d v(d(rng), d(rng), d(rng));
    ASSERT_NEAR(traction.dot(inverseKinematicsRobot(kField, v)),
                wrenchFromTraction(kField, traction).dot(v), 1e-10);
  }
  // Geometry by hand: wheel forces along 30°, 150°, 270°, each with moment arm L_w.
  const Eigen::Vector3d w = wrenchFromTraction(kField, {1.0, 2.0, 3.0});
  EXPECT_NEAR(w.x(), std::cos(kPi / 6) * 1.0 + std::cos(5 * kPi / 6) * 2.0, 1e-12);
  EXPECT_NEAR(w.y(), std::sin(kPi / 6) * 1.0 + std::sin(5 * kPi / 6) * 2.0 - 3.0, 1e-12);
  EXPECT_NEAR(w.z(), 0.195 * 6.0, 1e-12);
}

TEST(RigidBody, EqualWheelForcesGivePureRotation) {
  const RobotDynamics dyn(kField, kParams);
  const double force = 4.0;
  RobotState s;
  s.pose = {1.0, 2.0, 0.3};
  const double dt = 0.01;
  for (int k = 0; k < 100; ++k) s = dyn.stepWithTraction(s, Eigen::Vector3d::Constant(force), dt);
  const double alpha = 3.0 * 0.195 * force / kParams.yaw_inertia;  // ΣD·L_w / I_v
  EXPECT_NEAR(s.velocity.z(), alpha * 1.0, 1e-9);
  EXPECT_NEAR(s.velocity.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(s.pose.y, 2.0, 1e-12);
  EXPECT_NEAR(angleDiff(s.pose.theta, 0.3 + 0.5 * alpha), 0.0, 1e-9);
}

TEST(RigidBody, WheelForcesAlongOneDirectionAccelerateAtFOverM) {
  // Two front wheels pushing oppositely along their rolling directions: net √3·F along X_m.
  const Eigen::Vector3d a0 =
      rigidBodyAcceleration(30.0, 1.0, Eigen::Vector3d::Zero(), wrenchFromTraction(kField, {5.0, -5.0, 0.0}));
  EXPECT_NEAR(a0.x(), std::sqrt(3.0) * 5.0 / 30.0, 1e-12);
  EXPECT_NEAR(a0.y(), 0.0, 1e-12);
  EXPECT_NEAR(a0.z(), 0.0, 1e-12);
  // Any direction e: D_i = ⅔ F (d_i·e) gives exactly F e and no torque.
  const RobotDynamics dyn(kField, kParams);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const double dir = angle(rng);
    const double heading = angle(rng);
    const double f = 12.0;
    const Eigen::Vector3d traction =
        2.0 / 3.0 * f * inverseKinematicsRobot(kField, {std::cos(dir), std::sin(dir), 0.0});
    RobotState s;
    s.pose = {0.0, 0.0, heading};
    const double dt = 0.001;
    for (int k = 0; k < 500; ++k) s = dyn.stepWithTraction(s, traction, dt);
    const double t = 0.5;
    const double a = f / kParams.mass;
    // Along world direction heading + dir: x = ½ a t².
    ASSERT_NEAR(s.pose.x, 0.5 * a * t * t * std::cos(heading + dir), 1e-10);
    ASSERT_NEAR(s.pose.y, 0.5 * a * t * t * std::sin(heading + dir), 1e-10);
    ASSERT_NEAR(s.velocity.head<2>().norm(), a * t, 1e-10);
    ASSERT_NEAR(s.velocity.z(), 0.0, 1e-12);
  }
}

TEST(RigidBody, ZeroForceKeepsTheWorldVelocityWhileSpinning) {
  // No force and no torque: momentum is constant in the world, so the robot-frame velocity
  // must turn backwards at ω (the Coriolis terms of (3.9–3.10)).
  const RobotDynamics dyn(kField, kParams);
  RobotState s;
  s.velocity = {1.0, 0.0, 2.0};
  const double dt = 0.001;
  for (int k = 0; k < 2000; ++k) s = dyn.stepWithTraction(s, Eigen::Vector3d::Zero(), dt);
  const double t = 2.0;
  EXPECT_NEAR(s.pose.x, 1.0 * t, 1e-9);
  EXPECT_NEAR(s.pose.y, 0.0, 1e-9);
  EXPECT_NEAR(angleDiff(s.pose.theta, 2.0 * t), 0.0, 1e-9);
  EXPECT_NEAR(s.velocity.x(), std::cos(-2.0 * t), 1e-9);
  EXPECT_NEAR(s.velocity.y(), std::sin(-2.0 * t), 1e-9);
  EXPECT_NEAR(s.velocity.z(), 2.0, 1e-12);
  const RobotState still = dyn.stepWithTraction(RobotState{}, Eigen::Vector3d::Zero(), 0.02);
  EXPECT_EQ(still.velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(still.pose.x, 0.0);
}

// (3.16–3.18) in ERRATA's convention, with the coefficients exactly as printed.
TEST(DrivenModel, MatchesThePrintedCoefficientsAtThirtyDegrees) {
  const double m = kParams.mass, iv = kParams.yaw_inertia, r = kParams.wheel_radius;
  const double iw = kParams.wheel_inertia, c = kParams.wheel_friction, kf = kParams.drive_gain;
  const double lw = kField.wheel_distance;
  const double a1 = -3 * c / (3 * iw + 2 * m * r * r);
  const double a2 = 2 * m * r * r / (3 * iw + 2 * m * r * r);
  const double a3 = -3 * c * lw * lw / (3 * iw * lw * lw + iv * r * r);
  const double b1 = kf * r / (3 * iw + 2 * m * r * r);
  const double b2 = kf * r * lw / (3 * iw * lw * lw + iv * r * r);
  const RobotDynamics dyn(kField, kParams);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d v(d(rng), d(rng), 3 * d(rng));
    const Eigen::Vector3d u(d(rng), d(rng), d(rng));
    const Eigen::Vector3d acc = dyn.acceleration(v, u);
    const double w = v.z();
    ASSERT_NEAR(acc.x(), a1 * v.x() + a2 * v.y() * w + std::sqrt(3.0) * b1 * (u(0) - u(1)), 1e-10);
    ASSERT_NEAR(acc.y(), a1 * v.y() - a2 * v.x() * w + b1 * (u(0) + u(1) - 2 * u(2)), 1e-10);
    ASSERT_NEAR(acc.z(), a3 * w + b2 * (u(0) + u(1) + u(2)), 1e-10);
  }
}

TEST(DrivenModel, TractionFromTheWheelEquationReproducesTheBodyAcceleration) {
  // (3.14) gives D; (3.8–3.13) with that D must give the same v̇ as (3.16–3.18).
  const RobotDynamics dyn(kField, kParams);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d v(d(rng), d(rng), 3 * d(rng));
    const Eigen::Vector3d u(d(rng), d(rng), d(rng));
    const Eigen::Vector3d body = rigidBodyAcceleration(
        kParams.mass, kParams.yaw_inertia, v, wrenchFromTraction(kField, dyn.tractionForces(v, u)));
    ASSERT_LT((body - dyn.acceleration(v, u)).norm(), 1e-10);
  }
}

TEST(DrivenModel, EqualTorquesFromRestGiveTheClosedFormSpinUp) {
  const RobotDynamics dyn(kField, kParams);
  const double u = 0.05;
  const double lw = kField.wheel_distance, r = kParams.wheel_radius;
  const double den = 3 * kParams.wheel_inertia * lw * lw + kParams.yaw_inertia * r * r;
  const double a3 = -3 * kParams.wheel_friction * lw * lw / den;
  const double b2 = kParams.drive_gain * r * lw / den;
  RobotState s;
  const double dt = 0.01;
  for (int k = 0; k < 200; ++k) s = dyn.step(s, Eigen::Vector3d::Constant(u), dt);
  // ω̇ = a3 ω + 3 b2 u from rest: ω(t) = w∞(1 − e^{a3 t}), θ(t) = w∞(t − (e^{a3 t} − 1)/a3).
  const double t = 2.0;
  const double w_inf = -3 * b2 * u / a3;
  EXPECT_NEAR(s.velocity.z(), w_inf * (1 - std::exp(a3 * t)), 1e-9);
  EXPECT_NEAR(angleDiff(s.pose.theta, w_inf * (t - (std::exp(a3 * t) - 1) / a3)), 0.0, 1e-8);
  EXPECT_NEAR(s.velocity.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.pose.x, 0.0, 1e-12);
}

TEST(DrivenModel, TorqueBalancingFrictionHoldsAConstantVelocity) {
  // Steady driving: k_f u_i = c θ̇_i = c q̇_i / r on each wheel, so D = 0 and nothing accelerates.
  const RobotDynamics dyn(kField, kParams);
  const Eigen::Vector3d v(1.2, -0.4, 0.0);
  const Eigen::Vector3d u = kParams.wheel_friction / (kParams.drive_gain * kParams.wheel_radius) *
                            inverseKinematicsRobot(kField, v);
  EXPECT_LT(dyn.acceleration(v, u).norm(), 1e-12);
  EXPECT_LT(dyn.tractionForces(v, u).norm(), 1e-12);
  RobotState s;
  s.velocity = v;
  for (int k = 0; k < 100; ++k) s = dyn.step(s, u, 0.02);
  EXPECT_LT((s.velocity - v).norm(), 1e-12);
  EXPECT_NEAR(s.pose.x, 1.2 * 2.0, 1e-9);
}

TEST(DrivenModel, EnergyIsConservedWithoutFrictionAndDecaysWithIt) {
  const RobotDynamics lossless(kField, withWheel(kParams.wheel_inertia, 0.0));
  RobotState s;
  s.velocity = {1.0, 0.5, 3.0};
  const double e0 = lossless.kineticEnergy(s.velocity);
  for (int k = 0; k < 5000; ++k) s = lossless.step(s, Eigen::Vector3d::Zero(), 0.001);
  EXPECT_NEAR(lossless.kineticEnergy(s.velocity) / e0, 1.0, 1e-9);
  // Wheel inertia resists the robot-frame velocity turning: the world velocity is not constant.
  EXPECT_GT(s.velocity.z(), 0.0);

  const RobotDynamics lossy(kField, kParams);
  RobotState q;
  q.velocity = {1.0, 0.5, 3.0};
  double previous = lossy.kineticEnergy(q.velocity);
  for (int k = 0; k < 500; ++k) {
    q = lossy.step(q, Eigen::Vector3d::Zero(), 0.01);
    const double e = lossy.kineticEnergy(q.velocity);
    ASSERT_LT(e, previous);
    previous = e;
  }
  EXPECT_THROW((void)lossy.step(q, Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW((void)lossy.stepWithTraction(q, Eigen::Vector3d::Zero(), 2.0), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

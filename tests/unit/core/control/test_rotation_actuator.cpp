// The orientation loop of fig. 4.6: rotation PD (4.25), saturation (4.26) from the
// translation-priority bounds, and the identified actuator dynamics (3.21) of the kinematics
// module in the loop. The derivative term feeds back the actuator's actual rotation rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/control/rotation_pd.hpp"
#include "core/geometry/pose2.hpp"
#include "core/kinematics/actuator.hpp"
#include "core/kinematics/saturation.hpp"
#include "core/kinematics/three_wheel.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

// Smallest k2 for which s·den(s) + K·num(s)·(1 + k2 s) is Hurwitz for every K = k_a·k1 > 0,
// for the second-order ω actuator num = b1 s + b0, den = s² + a1 s + a0 of (3.21). The cubic
// s³ + (a1 + K b1 k2) s² + (a0 + K (b1 + b0 k2)) s + K b0 is Hurwitz iff its Routh term
// g(K) = (a1 + K b1 k2)(a0 + K (b1 + b0 k2)) − K b0 > 0; g is a quadratic in K with g(0) > 0.
double rootLocusCriticalDerivativeGain(const TransferFunction& tf) {
  const double b1 = tf.numerator.at(0), b0 = tf.numerator.at(1);
  const double a1 = tf.denominator.at(1), a0 = tf.denominator.at(2);
  const auto stable_for_all_gains = [&](double k2) {
    const double c2 = b1 * k2 * (b1 + b0 * k2);
    const double c1 = a1 * (b1 + b0 * k2) + a0 * b1 * k2 - b0;
    const double c0 = a1 * a0;
    return c1 >= 0.0 || c1 * c1 < 4.0 * c2 * c0;
  };
  double lo = 1e-4, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stable_for_all_gains(mid) ? hi : lo) = mid;
  }
  return hi;
}

TEST(RotationWithActuator, EnforcedThresholdIsTheRootLocusBoundOfTheOmegaActuator) {
  const TransferFunction tf = actuatorTransferOmega();
  ASSERT_EQ(tf.numerator.size(), 2u);
  ASSERT_EQ(tf.denominator.size(), 3u);
  EXPECT_NEAR(rootLocusCriticalDerivativeGain(tf), kMinStableDerivativeGain, 5e-4);
}

// The robot turning under the PD, its rotation rate through ActuatorModel (3.21), translating
// at a fixed world velocity whose robot-frame components set the bounds (translation priority).
struct ActuatorLoop {
  RobotGeometry geometry = RobotGeometry::fieldPlayer();
  double dt;
  ActuatorModel actuator{geometry, dt};
  Vec2 world_velocity = Vec2::Zero();
  bool bounded = false;
  double theta = 0.0;
  double unwrapped = 0.0;
  double largest_wheel_command = 0.0;

  explicit ActuatorLoop(double step) : dt(step) {}

  RotationPdOutput step(const RotationPd& pd, double theta_d) {
    const Vec2 v_robot = worldToRobotVelocity(world_velocity, theta);
    OmegaBounds b{-INFINITY, INFINITY};
    if (bounded) b = omegaBoundsForTranslation(geometry, v_robot);
    const double before = actuator.robotVelocity().z();
    const auto out = pd.compute({.theta = theta,
                                 .theta_desired = theta_d,
                                 .measured_rate = before,
                                 .lower_bound = b.lower,
                                 .upper_bound = b.upper});
    const Eigen::Vector3d command(v_robot.x(), v_robot.y(), out.omega);
    largest_wheel_command = std::max(
        largest_wheel_command, inverseKinematicsRobot(geometry, command).cwiseAbs().maxCoeff());
    const double after = actuator.stepRobot(command).z();
    const double turned = 0.5 * (before + after) * dt;  // the actuator output is smooth
    unwrapped += turned;
    theta = wrapAngle(theta + turned);
    return out;
  }
};

TEST(RotationWithActuator, ConvergesForTheChapter44GainsAndForK2Of006) {
  for (double k2 : {3.0, 0.06}) {
    const RotationPd pd({.k1 = 4.15, .k2 = k2});
    for (double dt : {0.02, 0.001}) {
      for (double e0 : {3.0, -3.0}) {
        SCOPED_TRACE(testing::Message() << "k2 " << k2 << " dt " << dt << " e0 " << e0);
        ActuatorLoop loop(dt);
        const double theta_d = -0.7;
        loop.theta = wrapAngle(theta_d - e0);
        const int steps = static_cast<int>(std::round(40.0 / dt));
        for (int i = 0; i < steps; ++i) loop.step(pd, theta_d);
        EXPECT_LT(std::abs(angleDiff(theta_d, loop.theta)), 1e-3);
        EXPECT_NEAR(loop.unwrapped, e0, 1e-3);  // no extra turn
      }
    }
  }
}

TEST(RotationWithActuator, StaysWithinTheTranslationPriorityBoundsWhileTranslating) {
  // 1.5 m/s along world x while turning by 3 rad: the bounds change as the robot turns, the
  // wheel commands must stay within q̇_m = 1.9 m/s, and the orientation still converges.
  const RotationPd pd;
  for (double e0 : {3.0, -3.0}) {
    ActuatorLoop loop(0.02);
    loop.world_velocity = {1.5, 0.0};
    loop.bounded = true;
    loop.theta = wrapAngle(-e0);
    int saturated = 0;
    for (int i = 0; i < 2000; ++i) saturated += loop.step(pd, 0.0).saturated;
    EXPECT_GT(saturated, 0);
    EXPECT_LE(loop.largest_wheel_command, 1.9 + 1e-9);
    EXPECT_LT(std::abs(loop.theta), 1e-3);
  }
}

// Largest |θ| over [t0, t1) of a 1 ms loop started 0.02 rad off θ_d = 0.
double largestError(const RotationPd& pd, double t0, double t1) {
  constexpr double dt = 1e-3;
  ActuatorLoop loop(dt);
  loop.theta = -0.02;
  double worst = 0.0;
  for (int i = 0; i * dt < t1; ++i) {
    if (i * dt >= t0) worst = std::max(worst, std::abs(loop.theta));
    loop.step(pd, 0.0);
  }
  return worst;
}

TEST(RotationWithActuator, BelowTheThresholdAHighGainLoopOscillatesAway) {
  // K = k1 = 35 lies inside the interval of gains (≈ 23.7 … 47.8) for which k2 = 0.05 leaves a
  // pair of closed-loop poles in the right half plane (real part ≈ +0.09 1/s, at ≈ 16 rad/s);
  // with k2 = 0.06 there is no such interval (real part ≈ −0.48 1/s). A 1 ms step keeps the
  // sampled loop close to the continuous analysis.
  const RotationPd unstable({.k1 = 35.0, .k2 = 0.05, .enforce_stability_condition = false});
  const RotationPd stable({.k1 = 35.0, .k2 = 0.06});
  EXPECT_GT(largestError(unstable, 25.0, 30.0), 5.0 * largestError(unstable, 0.0, 5.0));
  EXPECT_LT(largestError(stable, 25.0, 30.0), 1e-3 * largestError(stable, 0.0, 5.0));
}

}  // namespace
}  // namespace omni::core

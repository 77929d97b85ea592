#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/dribbling/point_e.hpp"
#include "trajectory_support.hpp"

namespace omni::core {
namespace {

using dribbling_test::SmoothTrajectory;
constexpr double kPi = std::numbers::pi;
const PointE kE(0.35);

TEST(PointE, SitsAtLAheadOfTheRobot) {
  const Pose2 robot{1.0, 2.0, kPi / 2};
  const Vec2 e = kE.position(robot);
  EXPECT_NEAR(e.x(), 1.0, 1e-12);
  EXPECT_NEAR(e.y(), 2.35, 1e-12);
  // The same point is (L, 0) in the robot frame.
  EXPECT_TRUE(robot.toLocal(e).isApprox(Vec2(0.35, 0.0), 1e-12));
}

TEST(PointE, VelocityIsTheDerivativeOfThePositionAlongARandomTrajectory) {
  const double h = 1e-5;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const SmoothTrajectory traj(seed);
    for (double t = 0.0; t < 5.0; t += 0.37) {
      const Vec2 fd = (kE.position(traj.pose(t + h)) - kE.position(traj.pose(t - h))) / (2 * h);
      const Vec2 v = kE.velocity(traj.pose(t).theta, traj.velocity(t), traj.omega(t));
      EXPECT_LT((v - fd).norm(), 1e-7) << "seed " << seed << " t " << t;
      // (7.9–7.10) from robot-frame inputs give the same velocity.
      const Vec2 v_robot = worldToRobotVelocity(traj.velocity(t), traj.pose(t).theta);
      EXPECT_LT((kE.velocityFromRobotFrame(traj.pose(t).theta, v_robot, traj.omega(t)) - fd).norm(),
                1e-7);
    }
  }
}

TEST(PointE, AccelerationIsTheSecondDerivativeOfThePosition) {
  const double h = 1e-4;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const SmoothTrajectory traj(seed);
    for (double t = 0.0; t < 5.0; t += 0.41) {
      const Vec2 fd = (kE.position(traj.pose(t + h)) - 2.0 * kE.position(traj.pose(t)) +
                       kE.position(traj.pose(t - h))) / (h * h);
      const Vec2 a = kE.acceleration(traj.pose(t).theta, traj.acceleration(t), traj.omega(t),
                                     traj.omegaDot(t));
      EXPECT_LT((a - fd).norm(), 1e-5) << "seed " << seed << " t " << t;
    }
  }
}

TEST(PointE, RobotInputsFromEVelocityRoundTrip) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double theta = kPi * d(rng);
    const double omega = 2.0 * d(rng);
    const Vec2 v_e(d(rng), d(rng));
    const Vec2 u = kE.robotVelocity(theta, v_e, omega);  // (7.26–7.27)
    EXPECT_LT((kE.velocity(theta, u, omega) - v_e).norm(), 1e-12);
    const Vec2 v_r(d(rng), d(rng));
    EXPECT_LT((kE.robotVelocity(theta, kE.velocity(theta, v_r, omega), omega) - v_r).norm(), 1e-12);
  }
}

TEST(PointE, RobotAccelerationFromEAccelerationRoundTrips) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const double theta = kPi * d(rng);
    const double omega = 2.0 * d(rng);
    const double omega_dot = 3.0 * d(rng);
    const Vec2 a_e(d(rng), d(rng));
    const Vec2 a_r = kE.robotAcceleration(theta, a_e, omega, omega_dot);
    EXPECT_LT((kE.acceleration(theta, a_r, omega, omega_dot) - a_e).norm(), 1e-12);
  }
}

TEST(PointE, PureRotationAboutRMovesEOnACircleOfRadiusL) {
  const Pose2 start{0.4, -0.7, 0.3};
  const double omega = 1.7;
  const int n = 3600;
  const double dt = 2.0 * kPi / omega / n;  // one full turn
  double arc = 0.0;
  Vec2 previous = kE.position(start);
  for (int k = 1; k <= n; ++k) {
    const Pose2 pose{start.x, start.y, start.theta + omega * dt * k};
    const Vec2 e = kE.position(pose);
    EXPECT_NEAR((e - start.position()).norm(), kE.distance(), 1e-12);
    const Vec2 v = kE.velocity(pose.theta, Vec2::Zero(), omega);
    EXPECT_NEAR(v.norm(), kE.distance() * omega, 1e-12);
    EXPECT_NEAR(v.dot(e - start.position()), 0.0, 1e-12);  // tangent to the circle
    const Vec2 r = e - start.position();
    EXPECT_GT(r.x() * v.y() - r.y() * v.x(), 0.0);          // counter-clockwise for ω > 0
    arc += (e - previous).norm();
    previous = e;
  }
  EXPECT_NEAR(arc, 2.0 * kPi * kE.distance(), 1e-6);
  EXPECT_LT((previous - kE.position(start)).norm(), 1e-9);
}

TEST(PointE, PathFollowingVelocityHasTheSpeedAndTheDirectionAgainstTheTangent) {
  const Vec2 along = pathFollowingVelocityOfE(1.2, 0.0, kPi / 3);
  EXPECT_NEAR(along.norm(), 1.2, 1e-12);
  EXPECT_NEAR(std::atan2(along.y(), along.x()), kPi / 3, 1e-12);
  const Vec2 left = pathFollowingVelocityOfE(0.8, kPi / 2, 0.0);  // straight to the left
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 0.8, 1e-12);
}

TEST(PointE, PathAccelerationIsTheNormalAccelerationInRobotAxes) {
  // E on a circle of radius ρ, counter-clockwise at speed v: its acceleration points to the
  // centre with magnitude v²/ρ. Expressed in the axes of a robot turned by Δθ against the
  // tangent it must equal the (7.12–7.13) components.
  const double rho = 1.6;
  const double v = 0.9;
  for (double phi : {0.0, 0.7, 2.9, -2.0}) {
    for (double dtheta : {0.0, 0.3, -0.6, 1.4}) {
      const Vec2 centre_dir = -unitVector(phi);   // from E (at angle φ on the circle) to O
      const double theta_p = phi + kPi / 2;       // tangent of a counter-clockwise circle
      const Vec2 a_world = v * v / rho * centre_dir;
      const Vec2 a_robot = rotate(a_world, -(theta_p + dtheta));
      EXPECT_LT((pathAccelerationOfERobotFrame(1.0 / rho, v, dtheta) - a_robot).norm(), 1e-12);
    }
  }
  EXPECT_EQ(pathAccelerationOfERobotFrame(0.0, 2.0, 0.4), Vec2::Zero());
}

TEST(PointE, ValidatesTheDistance) {
  EXPECT_THROW(PointE{0.0}, std::invalid_argument);
  EXPECT_THROW(PointE{-0.3}, std::invalid_argument);
  EXPECT_THROW(PointE{NAN}, std::invalid_argument);
  EXPECT_THROW(PointE{INFINITY}, std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

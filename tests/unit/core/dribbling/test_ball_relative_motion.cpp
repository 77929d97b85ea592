#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/dribbling/ball_relative_motion.hpp"
#include "core/dribbling/dribble_orientation.hpp"
#include "trajectory_support.hpp"

namespace omni::core {
namespace {

using dribbling_test::SmoothTrajectory;
constexpr double kPi = std::numbers::pi;
const PointE kE(0.35);

// The ball's position in the robot frame, r(t) = Rot(−θ)(B(t) − R(t)).
Vec2 relative(const Pose2& robot, const Vec2& ball) { return robot.toLocal(ball); }

TEST(BallRelativeMotion, MatchesFiniteDifferencesInTheMovingRobotFrame) {
  // A ball with a constant world acceleration and a robot on a random smooth trajectory; the
  // second difference of the ball's robot-frame coordinates is the relative acceleration.
  const double h = 1e-4;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const SmoothTrajectory traj(seed);
    const Vec2 b0(d(rng), d(rng));
    const Vec2 vb(d(rng), d(rng));
    const Vec2 ab(d(rng), d(rng));
    auto ball = [&](double t) { return Vec2(b0 + vb * t + 0.5 * ab * t * t); };
    for (double t = 0.0; t < 4.0; t += 0.53) {
      const Vec2 r_minus = relative(traj.pose(t - h), ball(t - h));
      const Vec2 r0 = relative(traj.pose(t), ball(t));
      const Vec2 r_plus = relative(traj.pose(t + h), ball(t + h));
      const BallInRobotFrame state{r0, (r_plus - r_minus) / (2 * h)};
      const Vec2 fd = (r_plus - 2.0 * r0 + r_minus) / (h * h);
      const double theta = traj.pose(t).theta;
      const Vec2 a = ballRelativeAcceleration(rotate(ab, -theta),
                                              rotate(traj.acceleration(t), -theta),
                                              traj.omega(t), traj.omegaDot(t), state);
      EXPECT_LT((a - fd).norm(), 1e-5) << "seed " << seed << " t " << t;

      // (7.18–7.19) through E's acceleration (robot axes) give the same.
      const Vec2 a_e = rotate(
          kE.acceleration(theta, traj.acceleration(t), traj.omega(t), traj.omegaDot(t)), -theta);
      const Vec2 a_dribble = ballRelativeAccelerationWhileDribbling(
          kE, rotate(ab, -theta), a_e, traj.omega(t), traj.omegaDot(t), state);
      EXPECT_LT((a_dribble - fd).norm(), 1e-5) << "seed " << seed << " t " << t;
    }
  }
}

TEST(BallRelativeMotion, ZeroForStraightConstantVelocityMotionWithFixedHeading) {
  const Vec2 e_acc = pathAccelerationOfERobotFrame(0.0, 1.5, 0.2);  // straight path
  for (const BallInRobotFrame& ball :
       {BallInRobotFrame{{kE.distance(), 0.0}, Vec2::Zero()},
        BallInRobotFrame{{0.5, -0.1}, Vec2::Zero()}}) {
    const Vec2 a = ballRelativeAccelerationWhileDribbling(kE, Vec2::Zero(), e_acc, 0.0, 0.0, ball);
    EXPECT_LT(a.norm(), 1e-15);
  }
}

TEST(BallRelativeMotion, IsTheCentrifugalAccelerationOnACircle) {
  // E runs counter-clockwise on a circle of radius ρ about O at speed v, the robot's heading
  // keeps a constant Δθ against E's tangent, so ω = v/ρ and ω̇ = 0. A ball that sits at E with
  // no relative velocity and that nothing pushes (a_B = 0) flies off on the tangent; seen from
  // the robot it accelerates away from O with v²/ρ.
  const double rho = 1.2;
  const double v = 1.0;
  const double omega = v / rho;
  const Vec2 o(0.3, -0.4);
  for (double dtheta : {0.0, 0.25, -0.5}) {
    auto robot_at = [&](double t) {
      const double phi = omega * t;
      const Vec2 e = o + rho * unitVector(phi);
      const double theta = phi + kPi / 2 + dtheta;
      const Vec2 r = e - kE.distance() * unitVector(theta);
      return Pose2{r.x(), r.y(), theta};
    };
    for (double t0 : {0.0, 1.3, 4.0}) {
      const Pose2 robot = robot_at(t0);
      const Vec2 e0 = kE.position(robot);
      const Vec2 ve = omega * rho * unitVector(omega * t0 + kPi / 2);
      const Vec2 outward_robot_axes = rotate((e0 - o).normalized(), -robot.theta);
      const BallInRobotFrame ball{{kE.distance(), 0.0}, Vec2::Zero()};
      const Vec2 a = ballRelativeAccelerationWhileDribbling(
          kE, Vec2::Zero(), pathAccelerationOfERobotFrame(1.0 / rho, v, dtheta), omega, 0.0, ball);
      EXPECT_NEAR(a.norm(), v * v / rho, 1e-12);
      EXPECT_LT((a - v * v / rho * outward_robot_axes).norm(), 1e-12);
      // The same from finite differences of the free ball B(t) = E(t0) + v_E (t − t0).
      const double h = 1e-4;
      auto r = [&](double dt) { return relative(robot_at(t0 + dt), Vec2(e0 + ve * dt)); };
      const Vec2 fd = (r(h) - 2.0 * r(0.0) + r(-h)) / (h * h);
      EXPECT_LT((a - fd).norm(), 1e-5);
      EXPECT_LT(((r(h) - r(-h)) / (2 * h)).norm(), 1e-8);  // it really starts at rest at E
    }
  }
}

TEST(BallRelativeMotion, NearEApproximationIsExactForABallRestingAtE) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  const BallInRobotFrame at_e{{kE.distance(), 0.0}, Vec2::Zero()};
  for (int i = 0; i < 1000; ++i) {
    const Vec2 a_b(d(rng), d(rng));
    const Vec2 a_e(d(rng), d(rng));
    const double omega = d(rng);
    const double omega_dot = d(rng);
    const Vec2 full = ballRelativeAccelerationWhileDribbling(kE, a_b, a_e, omega, omega_dot, at_e);
    EXPECT_LT((full - ballRelativeAccelerationNearE(a_b, a_e)).norm(), 1e-12);
  }
  // Away from E the rotation terms no longer cancel.
  const BallInRobotFrame off{{kE.distance() + 0.1, 0.05}, {0.2, 0.0}};
  EXPECT_GT((ballRelativeAccelerationWhileDribbling(kE, Vec2::Zero(), Vec2::Zero(), 1.0, 0.5, off) -
             ballRelativeAccelerationNearE(Vec2::Zero(), Vec2::Zero()))
                .norm(),
            0.1);
}

// The thesis' argument after (7.21): with Δθ of the same sign as c the inertial acceleration
// −c v² sin Δθ presses the ball into the robot, while −c v² cos Δθ pushes it to the outside of
// the curve.
TEST(BallRelativeMotion, TurningTheFrontIntoTheCurvePressesTheBall) {
  const DribbleOrientation orientation;
  const BallInRobotFrame at_e{{kE.distance(), 0.0}, Vec2::Zero()};
  for (double c : {-2.0, -0.5, 0.4, 1.5}) {
    for (double v : {0.5, 1.0, 2.0}) {
      const double dtheta = orientation.deviation(c, v);
      const Vec2 inertial =
          ballRelativeAccelerationNearE(Vec2::Zero(), pathAccelerationOfERobotFrame(c, v, dtheta));
      EXPECT_TRUE(dribblingCondition(at_e, inertial).pressed) << c << " " << v;
      EXPECT_LT(inertial.x(), 0.0);
      EXPECT_LT(inertial.y() * c, 0.0);  // towards the outside of the curve
      const Vec2 wrong_way =
          ballRelativeAccelerationNearE(Vec2::Zero(), pathAccelerationOfERobotFrame(c, v, -dtheta));
      EXPECT_FALSE(dribblingCondition(at_e, wrong_way).pressed) << c << " " << v;
    }
  }
}

TEST(BallRelativeMotion, DribblingConditionPredicates) {
  const BallInRobotFrame left{{0.35, 0.04}, Vec2::Zero()};
  EXPECT_TRUE(dribblingCondition(left, {-0.2, -0.1}).holds());
  EXPECT_FALSE(dribblingCondition(left, {-0.2, 0.1}).centring);  // drives it further left
  EXPECT_FALSE(dribblingCondition(left, {0.2, -0.1}).pressed);   // pulls it off the front
  const BallInRobotFrame right{{0.35, -0.04}, Vec2::Zero()};
  EXPECT_TRUE(dribblingCondition(right, {0.0, 0.3}).holds());
  // (7.4): projection on the front border.
  const Vec2 border = unitVector(2.0);
  EXPECT_TRUE(keepsBallAgainstBorder(-border, border));
  EXPECT_FALSE(keepsBallAgainstBorder(border, border));
  EXPECT_TRUE(keepsBallAgainstBorder(Vec2(-border.y(), border.x()), border));  // orthogonal
}

}  // namespace
}  // namespace omni::core

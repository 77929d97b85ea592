// The prediction model: the exact discretization (5.46–5.50) against independent integration,
// the wheel constraints (5.53c) at solutions, held inputs (5.53b), and agreement with core's
// double-precision forms of (4.4) and (7.26–7.27).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "core/control/orthogonal_projection.hpp"
#include "core/dribbling/point_e.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "core/nmpc/exact_discretization.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/nmpc_problem.hpp"
#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

// (3.2) integrated with many small Euler steps for a robot-frame velocity held constant.
Pose2 integrateFinely(Pose2 p, const Eigen::Vector3d& v, double tau) {
  const int n = 200000;
  const double dt = tau / n;
  for (int i = 0; i < n; ++i) {
    const Vec2 w = robotToWorldVelocity(v.head<2>(), p.theta);
    p.x += w.x() * dt;
    p.y += w.y() * dt;
    p.theta += v.z() * dt;
  }
  return p;
}

TEST(NmpcExactDiscretization, MatchesFineIntegrationOfTheKinematicModel) {
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(1.0, 0.3, 2.0), Eigen::Vector3d(-0.4, 0.8, -5.0),
                                  Eigen::Vector3d(0.7, -0.2, 1e-4)}) {
    const Pose2 start{0.3, -0.2, 0.7};
    const Pose2 exact = exactPoseStep(start, v, 0.2);
    const Pose2 fine = integrateFinely(start, v, 0.2);
    EXPECT_NEAR(exact.x, fine.x, 1e-5);
    EXPECT_NEAR(exact.y, fine.y, 1e-5);
    EXPECT_NEAR(exact.theta, fine.theta, 1e-9);
  }
}

TEST(NmpcExactDiscretization, ZeroRotationIsTheStraightStepAndTheLimitIsContinuous) {
  const Pose2 start{1.0, 2.0, std::numbers::pi / 3};
  const Eigen::Vector3d v(0.8, -0.5, 0.0);
  const Pose2 straight = exactPoseStep(start, v, 0.25);
  // (5.49–5.50): the robot-frame velocity rotated by θ, times τ.
  const Vec2 w = robotToWorldVelocity(v.head<2>(), start.theta);
  EXPECT_NEAR(straight.x, start.x + 0.25 * w.x(), 1e-15);
  EXPECT_NEAR(straight.y, start.y + 0.25 * w.y(), 1e-15);
  EXPECT_EQ(straight.theta, start.theta);
  // Across the series threshold and towards 0 the step changes continuously.
  for (double omega : {1e-9, 1e-5, 0.99 * kSeriesThreshold / 0.25, 1.01 * kSeriesThreshold / 0.25}) {
    const Pose2 turned = exactPoseStep(start, {v.x(), v.y(), omega}, 0.25);
    const Pose2 fine = integrateFinely(start, {v.x(), v.y(), omega}, 0.25);
    EXPECT_NEAR(turned.x, fine.x, 1e-6) << omega;
    EXPECT_NEAR(turned.y, fine.y, 1e-6) << omega;
  }
}

TEST(NmpcPrediction, EveryPredictedWheelSpeedIsWithinItsLimitAtTheSolution) {
  const auto eight = std::make_shared<EightPath>(EightPath::pathFollowing());
  const RobotGeometry g = RobotGeometry::fieldPlayer();
  int solved = 0;
  for (int variant = 0; variant < 4; ++variant) {
    NmpcParams p = variant % 2 == 0 ? NmpcParams::thesisOrthogonalProjection()
                                    : NmpcParams::thesisVirtualVehicle();
    // A fast robot with a large heading error: the unconstrained optimum would saturate.
    p.desired_speed = 1.6;
    p.horizon_steps = variant < 2 ? 3 : 8;
    p.control_steps = variant < 2 ? 3 : 4;
    p.max_cpu_time = 10.0;
    p.max_iterations = 200;
    NmpcController controller(p, eight);
    for (double s : {0.5, 1.5, 3.0, 4.5, 6.0}) {
      const PathPoint q = eight->at(s);
      for (double heading_error : {-2.5, 0.0, 2.5}) {
        const Pose2 start{q.position.x() + 0.05, q.position.y(), q.heading + heading_error};
        const NmpcResult r = controller.solve(start, s);
        if (!r.solved()) continue;
        ++solved;
        ASSERT_EQ(r.prediction.wheel_speeds.size(), static_cast<std::size_t>(p.horizon_steps));
        for (std::size_t j = 0; j < r.prediction.wheel_speeds.size(); ++j) {
          EXPECT_LE(r.prediction.wheel_speeds[j].cwiseAbs().maxCoeff(), g.max_wheel_speed + 1e-6);
          // The constraint is the kinematics of the predicted command (3.24), nothing else.
          EXPECT_LT((r.prediction.wheel_speeds[j] -
                     inverseKinematicsRobot(g, r.prediction.commands[j]))
                        .norm(),
                    1e-9);
        }
        EXPECT_LE(inverseKinematicsRobot(g, r.command).cwiseAbs().maxCoeff(),
                  g.max_wheel_speed + 1e-6);
        EXPECT_EQ(r.inputs.size(), p.control_steps * p.dimension());  // (5.53b)
      }
    }
  }
  EXPECT_GE(solved, 50);
}

// The prediction's poses are the exact steps of its own commands, and the inputs after N_c are
// the last one held: the robot-frame speed stays v_R and u_lat the same.
TEST(NmpcPrediction, PosesFollowTheCommandsAndInputsAreHeldAfterTheControlHorizon) {
  const auto line = std::make_shared<LinePath>(Vec2(-3.0, 0.0), Vec2(6.0, 0.0));
  NmpcParams p = NmpcParams::thesisOrthogonalProjection();
  p.horizon_steps = 6;
  p.control_steps = 2;
  NmpcProblem problem(p, line);
  problem.setInitialState({0.0, 0.3, 0.2}, 3.0);
  Eigen::VectorXd x(4);
  x << -0.5, 0.3, -0.2, 0.0;
  const NmpcPrediction pr = problem.predict(x);
  ASSERT_EQ(pr.poses.size(), 7u);
  for (int j = 0; j < 6; ++j) {
    const Pose2 next = exactPoseStep(pr.poses[static_cast<std::size_t>(j)],
                                     pr.commands[static_cast<std::size_t>(j)], p.tau);
    EXPECT_NEAR(next.x, pr.poses[static_cast<std::size_t>(j + 1)].x, 1e-12);
    EXPECT_NEAR(next.y, pr.poses[static_cast<std::size_t>(j + 1)].y, 1e-12);
    EXPECT_NEAR(pr.commands[static_cast<std::size_t>(j)].head<2>().norm(), p.desired_speed, 1e-12);
  }
  // On a straight line ω_d = 0, so ω = −u_rot: the held 0 from step 1 on.
  for (int j = 1; j < 6; ++j) EXPECT_NEAR(pr.commands[static_cast<std::size_t>(j)].z(), 0.0, 1e-12);
  EXPECT_NEAR(pr.commands[0].z(), -0.3, 1e-12);
  // ẏ_e = u_lat on a straight line without rotation (5.23): y_e falls by 0.2·τ per held step.
  for (int j = 2; j < 7; ++j) {
    EXPECT_NEAR(pr.errors[static_cast<std::size_t>(j)].x() -
                    pr.errors[static_cast<std::size_t>(j - 1)].x(),
                -0.2 * p.tau, 1e-9);
  }
}

TEST(NmpcPrediction, AgreesWithCoresProjectionRateAndPointE) {
  const auto circle = std::make_shared<CirclePath>(Vec2(0.0, 0.0), 1.0);
  NmpcParams p = NmpcParams::thesisOrthogonalProjection();
  NmpcProblem problem(p, circle);
  const Pose2 start{0.0, -1.2, 0.3};  // outside the circle, 0.2 m right of the tangent
  problem.setInitialState(start, 0.0);
  Eigen::VectorXd x(6);
  x << 0.4, 0.0, 0.0, 0.0, 0.0, 0.0;
  const NmpcPrediction pr = problem.predict(x);
  const double alpha_e = std::asin(0.4 / p.desired_speed);
  EXPECT_NEAR(pr.s_dot[0], projectionRate(p.desired_speed, alpha_e, 1.0, pr.errors[0].x()), 1e-9);

  // Dribbling: E moves with the commanded direction; the robot's velocity is (7.26–7.27).
  NmpcParams d = NmpcParams::thesisDribbling(0.25);
  d.orientation = OrientationMode::kConstant;
  NmpcProblem dribble(d, circle);
  dribble.setInitialState(start, 0.0);
  Eigen::VectorXd u(6);
  u << 0.2, -0.5, 0.0, 0.0, 0.0, 0.0;
  const NmpcPrediction pe = dribble.predict(u);
  const Eigen::Vector3d cmd = pe.commands[0];
  const PointE e(0.25);
  const Vec2 e_velocity = e.velocityFromRobotFrame(start.theta, cmd.head<2>(), cmd.z());
  EXPECT_NEAR(e_velocity.norm(), d.desired_speed, 1e-9);  // E moves at v_E
  EXPECT_NEAR(cmd.z(), 0.5, 1e-12);                         // ω = ω_d − u_rot, ω_d = 0
  const Vec2 r_world = e.robotVelocity(start.theta, e_velocity, cmd.z());
  EXPECT_LT((r_world - robotToWorldVelocity(cmd.head<2>(), start.theta)).norm(), 1e-12);
}

}  // namespace
}  // namespace omni::core

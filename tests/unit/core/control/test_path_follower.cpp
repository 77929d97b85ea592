// The complete loop of fig. 3.10: PathFollower → robot-frame command → identified actuator
// dynamics (3.19–3.21) at the 20 ms cycle → the nonlinear kinematics (3.2) → measured pose and
// rotation rate back into the follower.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "closed_loop.hpp"
#include "core/control/path_follower.hpp"
#include "core/kinematics/actuator.hpp"
#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kCycle = 0.02;

struct Robot {
  RobotGeometry geometry = RobotGeometry::fieldPlayer();
  ActuatorModel actuator{geometry, kCycle};
  Pose2 pose;
  bool ideal_translation = false;  // translation as commanded, only ω through (3.21)
  double largest_wheel_command = 0.0;

  // Applies one cycle's command and moves the robot by (3.2) with the actual velocities,
  // averaged over the cycle and rotated at the mid-cycle orientation.
  void apply(const Eigen::Vector3d& command) {
    largest_wheel_command = std::max(
        largest_wheel_command, inverseKinematicsRobot(geometry, command).cwiseAbs().maxCoeff());
    const Eigen::Vector3d before = actuator.robotVelocity();
    Eigen::Vector3d v = 0.5 * (before + actuator.stepRobot(command));
    if (ideal_translation) v.head<2>() = command.head<2>();
    const double turned = v.z() * kCycle;
    const Vec2 moved = robotToWorldVelocity(v.head<2>(), pose.theta + 0.5 * turned) * kCycle;
    pose = {pose.x + moved.x(), pose.y + moved.y(), wrapAngle(pose.theta + turned)};
  }
  double measuredRate() const { return actuator.robotVelocity().z(); }
};

TEST(PathFollower, RejectsInvalidInputs) {
  const auto line = std::make_shared<LinePath>(Vec2(0, 0), Vec2(5, 0));
  const auto g = RobotGeometry::fieldPlayer();
  EXPECT_THROW(PathFollower(nullptr, {}, g), std::invalid_argument);
  EXPECT_THROW(PathFollower(line, {}, g, {.orthogonal_projection = {.gain = -1.0}}),
               std::invalid_argument);
  EXPECT_THROW(PathFollower(line, {}, g, {.rotation = {.k2 = 0.05}}), std::invalid_argument);
  EXPECT_THROW(PathFollower(line, {}, g, {.constant_orientation = NAN}), std::invalid_argument);
  PathFollower ok(line, {}, g);
  EXPECT_THROW(ok.step({}, 0.0, -1.0), std::invalid_argument);
  EXPECT_THROW(ok.reset(nullptr, {}), std::invalid_argument);
}

TEST(PathFollower, CommandIsTheTranslationInputInTheRobotFrame) {
  // Unsaturated: the robot-frame command rotated by θ is exactly (u1, u2) of (3.5).
  const auto line = std::make_shared<LinePath>(Vec2(0, 0), Vec2(5, 0));
  PathFollower follower(line, {1.0, 0.3, 0.8}, RobotGeometry::fieldPlayer(),
                        {.constant_orientation = 0.8});
  const auto out = follower.step({1.0, 0.3, 0.8}, 0.0, kCycle);
  const Vec2 world = robotToWorldVelocity(out.command.head<2>(), 0.8);
  EXPECT_NEAR(world.x(), out.world_translation.x(), 1e-12);
  EXPECT_NEAR(world.y(), out.world_translation.y(), 1e-12);
  EXPECT_NEAR(out.command.z(), 0.0, 1e-12);  // already at θ_d and not turning
  EXPECT_NEAR(out.lateral_error, 0.3, 1e-12);
}

TEST(PathFollower, OppositeHeadingOnALineBothMethods) {
  // Translation and rotation are decoupled (3.5): starting 0.5 m off the path and facing
  // backwards, the robot reaches the path and turns round to θ_d = θ_P.
  const Vec2 a(-1.0, 0.5), b(40.0, 8.0);
  const auto line = std::make_shared<LinePath>(a, b);
  const Vec2 d = (b - a).normalized(), n(-d.y(), d.x());
  const double heading = std::atan2(d.y(), d.x());
  for (auto method :
       {TranslationMethod::kOrthogonalProjection, TranslationMethod::kVirtualVehicle}) {
    for (double offset : {0.5, -0.5}) {
      SCOPED_TRACE(testing::Message()
                   << "method " << static_cast<int>(method) << " offset " << offset);
      Robot robot;
      const Vec2 p0 = a + 1.0 * d + offset * n;
      robot.pose = {p0.x(), p0.y(), wrapAngle(heading + kPi - 0.05)};
      PathFollower follower(line, robot.pose, robot.geometry,
                            {.method = method, .constant_orientation = heading});
      for (int i = 0; i < 1500; ++i)
        robot.apply(follower.step(robot.pose, robot.measuredRate(), kCycle).command);
      EXPECT_LT(std::abs(test::signedLineDistance(robot.pose.position(), a, d)), 0.01);
      EXPECT_LT(std::abs(angleDiff(robot.pose.theta, heading)), 1e-3);
      EXPECT_LE(robot.largest_wheel_command, 1.9 + 1e-9);
    }
  }
}

TEST(PathFollower, SteadyOrientationLagOnACircleWithTheCurvatureLaw) {
  // On a circle θ_d = θ_P + a·v²/r turns at v/r. With the rate fed forward, the PD settles
  // where k1·e_θ·G(0) = v/r (G(0) ≈ 0.994 the DC gain of (3.21)), i.e. a constant lag
  // e_θ = (v/r)/(k1·G(0)), independent of k2. The translation is applied as commanded here:
  // through (3.19–3.20), whose DC gains exceed 1, the robot would run ≈ 1 % fast and slightly
  // inside the circle, and θ̇_d (computed from v_d) would no longer be the robot's true rate.
  const double r = 1.5, v = 1.0;
  const auto circle = std::make_shared<CirclePath>(Vec2(0.5, -0.2), r, true);
  const double dc_gain = actuatorTransferOmega().dcGain();
  for (auto method :
       {TranslationMethod::kOrthogonalProjection, TranslationMethod::kVirtualVehicle}) {
    Robot robot;
    robot.ideal_translation = true;
    const Vec2 p0 = circle->at(0.0).position;
    robot.pose = {p0.x(), p0.y(), circle->at(0.0).heading};
    PathFollower follower(circle, robot.pose, robot.geometry,
                          {.method = method, .orientation = OrientationMode::kCurvature});
    PathFollowerOutput out;
    for (int i = 0; i < 3000; ++i) {
      out = follower.step(robot.pose, robot.measuredRate(), kCycle);
      robot.apply(out.command);
    }
    EXPECT_NEAR(out.rotation.error, (v / r) / (4.15 * dc_gain), 2e-3);
    EXPECT_NEAR(out.orientation_reference.rate, v / r, 2e-3);
    EXPECT_FALSE(out.rotation.saturated);
  }
}

// One eight (4.27–4.28) run at v_d = 1 m/s from the top of the upper lobe.
struct EightRun {
  double max_distance_settled = 0.0;  // after the first 10 s
  double max_orientation_error_settled = 0.0;
  double final_orientation_error = 0.0;
  int saturated_cycles = 0;
  int reduced_cycles = 0;
  double largest_wheel_command = 0.0;
};

EightRun runEight(TranslationMethod method, OrientationMode mode, double theta0) {
  const auto path = std::make_shared<EightPath>(EightPath::pathFollowing());
  const test::EightCurve curve;
  Robot robot;
  const PathPoint top = path->at(path->arcLengthAt(kPi / 2));
  robot.pose = {top.position.x(), top.position.y(), theta0};
  PathFollower follower(path, robot.pose, robot.geometry,
                        {.method = method, .orientation = mode, .constant_orientation = 0.0});
  EightRun run;
  for (int i = 0; i < 3000; ++i) {  // 60 s: almost four laps
    const auto out = follower.step(robot.pose, robot.measuredRate(), kCycle);
    robot.apply(out.command);
    run.saturated_cycles += out.rotation.saturated;
    run.reduced_cycles += out.translation_reduced;
    if (i * kCycle >= 10.0) {
      run.max_distance_settled =
          std::max(run.max_distance_settled, curve.distance(robot.pose.position()));
      run.max_orientation_error_settled =
          std::max(run.max_orientation_error_settled, std::abs(out.rotation.error));
    }
    run.final_orientation_error = out.rotation.error;
  }
  run.largest_wheel_command = robot.largest_wheel_command;
  return run;
}

TEST(PathFollower, EightWithConstantOrientationMeetsTheChapter44Figures) {
  // Ch. 4.4 (real robot): distance error below 0.26 m, orientation error mostly below 0.2 rad,
  // no wheel saturation with θ_d = 0. Here the same controllers on the identified actuator
  // model; also from the opposite heading θ = π, which needs the wheels' full range at first.
  for (auto method :
       {TranslationMethod::kOrthogonalProjection, TranslationMethod::kVirtualVehicle}) {
    for (double theta0 : {0.0, kPi}) {
      SCOPED_TRACE(testing::Message()
                   << "method " << static_cast<int>(method) << " theta0 " << theta0);
      const EightRun run = runEight(method, OrientationMode::kConstant, theta0);
      EXPECT_LT(run.max_distance_settled, 0.26);
      EXPECT_LT(run.max_orientation_error_settled, 0.2);
      EXPECT_LT(std::abs(run.final_orientation_error), 1e-3);
      EXPECT_LE(run.largest_wheel_command, 1.9 + 1e-9);
      EXPECT_EQ(run.reduced_cycles, 0);
      if (theta0 == 0.0) {
        EXPECT_EQ(run.saturated_cycles, 0);
        EXPECT_LT(run.largest_wheel_command, 1.9);
      }
    }
  }
}

TEST(PathFollower, EightWithTheCurvatureLawSaturatesButKeepsTheTranslation) {
  // (4.29) asks for a lead of up to 0.9·10 rad at the 0.1 m tips: the rotation saturates
  // (ch. 4.4, fig. 4.9), translation priority keeps v_d, and the path is still followed.
  for (auto method :
       {TranslationMethod::kOrthogonalProjection, TranslationMethod::kVirtualVehicle}) {
    SCOPED_TRACE(static_cast<int>(method));
    const EightRun run = runEight(method, OrientationMode::kCurvature, 0.0);
    EXPECT_GT(run.saturated_cycles, 0);
    EXPECT_EQ(run.reduced_cycles, 0);
    EXPECT_LE(run.largest_wheel_command, 1.9 + 1e-9);
    EXPECT_LT(run.max_distance_settled, 0.26);
  }
}

}  // namespace
}  // namespace omni::core

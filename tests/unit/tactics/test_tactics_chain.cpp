// The lockstep chain without DDS: per tick k the frame of tick k → EnvironmentModel → world
// model k → Tactics → drive k → the board's answer (odometry of the motion up to tick k) →
// the plant runs to tick k + 1. The world model's pose is thus odometry one cycle old,
// extrapolated by the environment model, exactly as in field_sim.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "core/paths/path_factory.hpp"
#include "environment_model/environment_model.hpp"
#include "robot_plant.hpp"
#include "tactics/tactics.hpp"
#include "tactics_test_support.hpp"

namespace omni::tactics {
namespace {

using test_support::frameAt;
using test_support::kTick;
using test_support::odometryAt;

struct ChainCase {
  core::TranslationMethod method;
  core::OrientationMode orientation;
};

class Chain : public ::testing::TestWithParam<ChainCase> {};

TEST_P(Chain, FollowsTheEightWithOdometryOneCycleOldAndTheDefaultGains) {
  const ChainCase c = GetParam();
  frame::HealthStats health("chain");
  const core::Pose2 start{-0.3, 0.4, 1.0};  // off the path, turned 1 rad from θ_d

  environment_model::EnvironmentModelParams ep;
  ep.robot = 3;
  ep.start_pose = start;
  environment_model::EnvironmentModel model(ep, health);
  TacticsParams tp;  // the default follower parameters, as the config gives them
  tp.robot = 3;
  tp.path = core::makeNamedPath("eight");
  tp.follower.method = c.method;
  tp.follower.orientation = c.orientation;
  Tactics tactics(tp, health);
  RobotPlant robot(start);

  const auto geometry = core::RobotGeometry::fieldPlayer();
  core::Pose2 before = start;
  std::optional<double> hint;
  double max_distance = 0.0;
  double max_orientation = 0.0;
  for (std::int64_t k = 0; k < 1500; ++k) {  // 30 s
    const auto world = model.step(frameAt(3, k)).world;
    ASSERT_TRUE(world.has_value());
    const auto out = tactics.step(*world);
    ASSERT_TRUE(out.drive.has_value()) << k;
    EXPECT_EQ(out.drive->stamp_ns(), k * kTick);
    const Eigen::Vector3d wheels = core::inverseKinematicsRobot(
        geometry, Eigen::Vector3d(out.drive->vx(), out.drive->vy(), out.drive->omega()));
    ASSERT_TRUE(core::wheelsWithinLimit(wheels, geometry.max_wheel_speed, 1e-9)) << k;

    // The board answers drive k with the motion up to tick k (none before tick 0).
    ASSERT_FALSE(model.step(odometryAt(3, k, before, robot.pose())).rejected.has_value()) << k;

    before = robot.pose();
    robot.drive(*out.drive);

    const core::PathProjection truth = tp.path->project(robot.pose().position(), hint);
    hint = truth.point.s;
    if (k >= 500) {  // after 10 s
      max_distance = std::max(max_distance, std::abs(truth.signed_distance));
      if (c.orientation == core::OrientationMode::kConstant) {
        max_orientation = std::max(max_orientation, std::abs(core::wrapAngle(robot.pose().theta)));
      }
    }
  }
  // The thesis' figures for the eight (ch. 4.4, DESIGN §6): distance < 0.26 m, orientation
  // error mostly < 0.2 rad.
  EXPECT_LT(max_distance, 0.26);
  EXPECT_LT(max_orientation, 0.2);
  EXPECT_EQ(health.snapshot(0).counter(frame::kInvalidMessages), 0U);
  EXPECT_EQ(health.snapshot(0).counter(kUnsafeCommands), 0U);
}

INSTANTIATE_TEST_SUITE_P(Controllers, Chain,
                         ::testing::Values(ChainCase{core::TranslationMethod::kOrthogonalProjection,
                                                     core::OrientationMode::kConstant},
                                           ChainCase{core::TranslationMethod::kVirtualVehicle,
                                                     core::OrientationMode::kConstant},
                                           ChainCase{core::TranslationMethod::kOrthogonalProjection,
                                                     core::OrientationMode::kCurvature},
                                           ChainCase{core::TranslationMethod::kVirtualVehicle,
                                                     core::OrientationMode::kCurvature}));

// Large reversals of the commanded ω (a sign change with |ω| > 1 rad/s) over 10 s of the
// chain's loop with rotation gains k1, k2, starting 0.5 rad off θ_d.
int omegaReversals(double k1, double k2) {
  frame::HealthStats health("chain");
  environment_model::EnvironmentModelParams ep;
  ep.robot = 3;
  ep.start_pose = {0.0, 0.0, 0.5};
  environment_model::EnvironmentModel model(ep, health);
  TacticsParams tp;
  tp.robot = 3;
  tp.path = core::makeNamedPath("eight");
  tp.follower.rotation.k1 = k1;
  tp.follower.rotation.k2 = k2;
  Tactics tactics(tp, health);
  RobotPlant robot(ep.start_pose);
  core::Pose2 before = ep.start_pose;
  int reversals = 0;
  double last_omega = 0.0;
  for (std::int64_t k = 0; k < 500; ++k) {
    const auto out = tactics.step(*model.step(frameAt(3, k)).world);
    model.step(odometryAt(3, k, before, robot.pose()));
    before = robot.pose();
    robot.drive(*out.drive);
    if (out.drive->omega() * last_omega < 0.0 && std::abs(out.drive->omega()) > 1.0) ++reversals;
    last_omega = out.drive->omega();
  }
  return reversals;
}

TEST(Chain, TheThesisDerivativeGainMakesOmegaChatterTheDefaultDoesNot) {
  // Why the default k2 is 0.2 (kDefaultRotationK2).
  EXPECT_EQ(omegaReversals(kDefaultRotationK1, kDefaultRotationK2), 0);
  EXPECT_GT(omegaReversals(4.15, 3.0), 25);
}

}  // namespace
}  // namespace omni::tactics

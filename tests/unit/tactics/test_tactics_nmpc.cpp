// Tactics with the NMPC (tactics.controller nmpc-op | nmpc-vv): closed loop on core's robot
// model (identified actuators, wheel limit) fed with the true pose, the health counters, the
// fallback through the time cap, and the configuration keys; without DDS.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/paths/path_factory.hpp"
#include "environment_model/environment_model.hpp"
#include "frame/cli.hpp"
#include "frame/config.hpp"
#include "robot_plant.hpp"
#include "tactics/nmpc_stats.hpp"
#include "tactics/tactics.hpp"
#include "tactics/tactics_config.hpp"
#include "tactics_test_support.hpp"

namespace omni::tactics {
namespace {

using test_support::frameAt;
using test_support::kTick;
using test_support::odometryAt;
using test_support::tacticsConfig;
using test_support::tacticsParams;
using test_support::worldAt;

TacticsParams nmpcParams(bool vv) {
  TacticsParams p;
  p.team = 0;
  p.robot = 5;
  p.path = core::makeNamedPath("eight");
  p.follower.method =
      vv ? core::TranslationMethod::kVirtualVehicle : core::TranslationMethod::kOrthogonalProjection;
  p.nmpc = vv ? core::NmpcParams::thesisVirtualVehicle() : core::NmpcParams::thesisOrthogonalProjection();
  p.nmpc->delay = kDefaultNmpcDelay;
  p.nmpc->max_cpu_time = 10.0;  // behavioural: never cut by time
  return p;
}

struct LoopRun {
  double max_distance = 0.0;
  double max_wheel = 0.0;
  std::uint64_t solves = 0;
  std::uint64_t fallbacks = 0;
};

LoopRun runEight(TacticsParams p, double seconds) {
  frame::HealthStats health("tactics");
  const auto path = p.path;
  Tactics tactics(std::move(p), health);
  RobotPlant robot({0.0, 0.0, 0.0});
  LoopRun r;
  std::optional<double> hint;
  const int ticks = static_cast<int>(seconds / 0.02);
  for (int k = 1; k <= ticks; ++k) {
    const TacticsOutput out = tactics.step(worldAt(k * kTick, robot.pose()));
    EXPECT_TRUE(out.drive.has_value());
    if (!out.drive) break;
    const Eigen::Vector3d cmd(out.drive->vx(), out.drive->vy(), out.drive->omega());
    r.max_wheel = std::max(
        r.max_wheel,
        core::inverseKinematicsRobot(core::RobotGeometry::fieldPlayer(), cmd).cwiseAbs().maxCoeff());
    robot.drive(*out.drive);
    const core::PathProjection q = path->project(robot.pose().position(), hint);
    hint = q.point.s;
    if (k > 100) r.max_distance = std::max(r.max_distance, std::abs(q.signed_distance));
  }
  const frame::HealthSnapshot s = health.snapshot(0);
  r.solves = s.counter(kNmpcSolves);
  r.fallbacks = s.counter(kNmpcFallbacks);
  EXPECT_EQ(s.counter(kUnsafeCommands), 0u);
  // The solve-time figures health carries: refreshed every kNmpcFigureEvery solves.
  for (std::string_view key : {kNmpcSolveMsMedian, kNmpcSolveMsP99, kNmpcSolveMsMax}) {
    EXPECT_EQ(s.values.count(key), 1u) << key;
  }
  if (s.values.count(kNmpcSolveMsMax) == 1 && s.values.count(kNmpcSolveMsMedian) == 1) {
    EXPECT_GT(s.values.find(kNmpcSolveMsMedian)->second, 0.0);
    EXPECT_LE(s.values.find(kNmpcSolveMsMedian)->second, s.values.find(kNmpcSolveMsMax)->second);
  }
  return r;
}

TEST(TacticsNmpc, FollowsTheEightInClosedLoopWithoutFallback) {
  for (bool vv : {false, true}) {
    const LoopRun r = runEight(nmpcParams(vv), 14.0);
    EXPECT_EQ(r.solves, 699u) << vv;  // the first model is answered without a solve
    EXPECT_EQ(r.fallbacks, 0u) << vv;
    // Ch. 4.4's real robot stayed within 0.26 m; core's model with actuator lag must too.
    EXPECT_LT(r.max_distance, 0.26) << vv;
    EXPECT_LE(r.max_wheel, 1.9 + 1e-9) << vv;
  }
}

// The lockstep chain without DDS (as test_tactics_chain.cpp): the world model's pose is
// odometry one cycle old, extrapolated by the environment model.
LoopRun runChain(TacticsParams tp, double seconds) {
  frame::HealthStats health("chain");
  const core::Pose2 start{0.0, 0.0, 0.0};
  environment_model::EnvironmentModelParams ep;
  ep.robot = 5;
  ep.start_pose = start;
  environment_model::EnvironmentModel model(ep, health);
  const auto path = tp.path;
  Tactics tactics(std::move(tp), health);
  RobotPlant robot(start);
  core::Pose2 before = start;
  std::optional<double> hint;
  LoopRun r;
  const auto ticks = static_cast<std::int64_t>(seconds / 0.02);
  for (std::int64_t k = 0; k < ticks; ++k) {
    const auto world = model.step(frameAt(5, k)).world;
    EXPECT_TRUE(world.has_value());
    if (!world) break;
    const auto out = tactics.step(*world);
    EXPECT_TRUE(out.drive.has_value());
    if (!out.drive) break;
    EXPECT_FALSE(model.step(odometryAt(5, k, before, robot.pose())).rejected.has_value());
    before = robot.pose();
    robot.drive(*out.drive);
    const core::PathProjection q = path->project(robot.pose().position(), hint);
    hint = q.point.s;
    if (k >= 250) r.max_distance = std::max(r.max_distance, std::abs(q.signed_distance));
  }
  r.solves = health.snapshot(0).counter(kNmpcSolves);
  r.fallbacks = health.snapshot(0).counter(kNmpcFallbacks);
  r.max_wheel = robot.pose().position().norm();  // reused: the robot must have moved
  return r;
}

TEST(TacticsNmpc, FollowsTheEightThroughTheChainsOdometry) {
  for (bool vv : {false, true}) {
    TacticsParams p = nmpcParams(vv);
    p.robot = 5;
    const LoopRun r = runChain(p, 14.0);
    EXPECT_EQ(r.fallbacks, 0u) << vv;
    EXPECT_LT(r.max_distance, 0.26) << vv;
  }
}

TEST(TacticsNmpc, TheTimeCapFallsBackToTheNonlinearControllerAndCountsIt) {
  TacticsParams p = nmpcParams(false);
  p.nmpc->max_cpu_time = 1e-9;
  p.nmpc->warm_start = false;
  frame::HealthStats health("tactics");
  Tactics tactics(std::move(p), health);
  RobotPlant robot({0.0, 0.3, 1.0});
  for (int k = 1; k <= 50; ++k) {
    const TacticsOutput out = tactics.step(worldAt(k * kTick, robot.pose()));
    ASSERT_TRUE(out.drive.has_value());
    robot.drive(*out.drive);
  }
  const frame::HealthSnapshot s = health.snapshot(0);
  EXPECT_EQ(s.counter(kNmpcSolves), 49u);  // the first model is answered without a solve
  EXPECT_EQ(s.counter(kNmpcFallbacks), 49u);
  EXPECT_EQ(s.counter(kNmpcTimeouts), 49u);
  ASSERT_NE(tactics.nmpc(), nullptr);
  const std::string json = nmpcStatsJson(*tactics.nmpc());
  EXPECT_NE(json.find("\"fallbacks\":49"), std::string::npos) << json;
  EXPECT_NE(json.find("\"solve_ms_p99\":"), std::string::npos) << json;
  // The robot still approached the path under the fallback.
  EXPECT_LT(std::abs(robot.pose().y), 0.3);
}

// The first model and a model after a gap are answered without a solve (kNmpcSkipped).
TEST(TacticsNmpc, TheFirstModelAndModelsAfterAGapAreAnsweredWithoutASolve) {
  frame::HealthStats health("tactics");
  Tactics tactics(nmpcParams(false), health);
  RobotPlant robot({0.0, 0.0, 0.0});
  std::int64_t stamp = 0;
  for (int k = 0; k < 30; ++k) {
    stamp += (k == 10 || k == 20) ? 4 * kTick : kTick;  // two gaps of three missed models
    const TacticsOutput out = tactics.step(worldAt(stamp, robot.pose()));
    ASSERT_TRUE(out.drive.has_value());
    robot.drive(*out.drive);
  }
  const frame::HealthSnapshot s = health.snapshot(0);
  EXPECT_EQ(s.counter(kNmpcSkipped), 3u);
  EXPECT_EQ(s.counter(kNmpcSolves), 27u);
  EXPECT_EQ(s.counter(kNmpcFallbacks), 0u);
  EXPECT_EQ(tactics.nmpc()->skipped(), 3u);
  EXPECT_EQ(tactics.nmpc()->solves(), 27u);
}

TEST(TacticsNmpc, InvalidNmpcParametersAreRejected) {
  TacticsParams p = nmpcParams(true);
  p.nmpc->terminal_gains[0] = 100.0;  // violates (5.41)
  frame::HealthStats health("tactics");
  EXPECT_THROW(Tactics(std::move(p), health), std::invalid_argument);
}

TEST(TacticsNmpcConfig, ControllerKeysSelectTheNmpcWithTheThesisParameters) {
  EXPECT_FALSE(tacticsParams({}).nmpc.has_value());
  EXPECT_FALSE(tacticsParams({{"tactics.controller", "vv"}}).nmpc.has_value());
  const TacticsParams op = tacticsParams({{"tactics.controller", "nmpc-op"}});
  ASSERT_TRUE(op.nmpc.has_value());
  EXPECT_EQ(op.nmpc->formulation, core::NmpcFormulation::kOrthogonalProjection);
  EXPECT_EQ(op.follower.method, core::TranslationMethod::kOrthogonalProjection);
  EXPECT_EQ(op.nmpc->horizon_steps, 3);
  EXPECT_EQ(op.nmpc->control_steps, 3);
  EXPECT_DOUBLE_EQ(op.nmpc->tau, 0.2);
  EXPECT_DOUBLE_EQ(op.nmpc->q[0], 0.4);
  EXPECT_DOUBLE_EQ(op.nmpc->r[1], 0.1);
  EXPECT_DOUBLE_EQ(op.nmpc->delay, kDefaultNmpcDelay);
  EXPECT_DOUBLE_EQ(op.nmpc->max_cpu_time, 0.015);
  EXPECT_EQ(op.nmpc->hessian, core::NmpcHessian::kExact);
  const TacticsParams vv = tacticsParams({{"tactics.controller", "nmpc-vv"},
                                          {"tactics.orientation", "dynamic"},
                                          {"tactics.nmpc_horizon", "10"},
                                          {"tactics.nmpc_tau", "0.06"},
                                          {"tactics.nmpc_delay", "0.25"},
                                          {"tactics.nmpc_hessian", "lbfgs"},
                                          {"tactics.speed", "1.5"}});
  ASSERT_TRUE(vv.nmpc.has_value());
  EXPECT_EQ(vv.nmpc->formulation, core::NmpcFormulation::kVirtualVehicle);
  EXPECT_EQ(vv.follower.method, core::TranslationMethod::kVirtualVehicle);
  EXPECT_DOUBLE_EQ(vv.nmpc->q[2], 1.4);
  EXPECT_EQ(vv.nmpc->orientation, core::OrientationMode::kCurvature);
  EXPECT_DOUBLE_EQ(vv.nmpc->curvature_coefficient, 0.5);  // fig. 5.7
  EXPECT_EQ(vv.nmpc->horizon_steps, 10);
  EXPECT_DOUBLE_EQ(vv.nmpc->tau, 0.06);
  EXPECT_DOUBLE_EQ(vv.nmpc->delay, 0.25);
  EXPECT_EQ(vv.nmpc->hessian, core::NmpcHessian::kLimitedMemory);
  EXPECT_DOUBLE_EQ(vv.nmpc->desired_speed, 1.5);
  EXPECT_FALSE(nmpcStatsFileFromConfig(tacticsConfig("4", {})).has_value());
  EXPECT_EQ(
      *nmpcStatsFileFromConfig(tacticsConfig("4", {{"tactics.nmpc_stats_file", "/tmp/x.json"}})),
      "/tmp/x.json");
}

TEST(TacticsNmpcConfig, OutOfRangeKeysAreConfigErrors) {
  EXPECT_THROW(tacticsParams({{"tactics.controller", "nmpc-xx"}}), frame::ConfigError);
  EXPECT_THROW(tacticsParams({{"tactics.controller", "nmpc-op"}, {"tactics.nmpc_horizon", "21"}}),
               frame::ConfigError);
  EXPECT_THROW(tacticsParams({{"tactics.controller", "nmpc-op"}, {"tactics.nmpc_time_cap", "0"}}),
               frame::ConfigError);
}

}  // namespace
}  // namespace omni::tactics

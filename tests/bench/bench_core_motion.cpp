// Per-call cost of the motion library: kinematics, saturation, actuator model, controllers.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/control/orthogonal_projection.hpp"
#include "core/control/path_follower.hpp"
#include "core/control/rotation_pd.hpp"
#include "core/control/virtual_vehicle.hpp"
#include "core/kinematics/actuator.hpp"
#include "core/kinematics/saturation.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "core/paths/eight_path.hpp"

namespace {

using namespace omni::core;

const RobotGeometry kGeometry = RobotGeometry::fieldPlayer();

void BM_InverseKinematicsWorld(benchmark::State& state) {
  Eigen::Vector3d v(0.8, -0.3, 1.2);
  double theta = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inverseKinematicsWorld(kGeometry, v, theta));
    theta += 1e-3;
  }
}
BENCHMARK(BM_InverseKinematicsWorld);

void BM_ForwardKinematicsWorld(benchmark::State& state) {
  Eigen::Vector3d q(1.0, -0.4, 0.7);
  double theta = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forwardKinematicsWorld(kGeometry, q, theta));
    theta += 1e-3;
  }
}
BENCHMARK(BM_ForwardKinematicsWorld);

void BM_SaturationAllocation(benchmark::State& state) {
  Eigen::Vector3d desired(1.8, 0.9, 4.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(allocateSaturation(kGeometry, desired, MotionPriority::kTranslation));
    desired.z() += 1e-6;
  }
}
BENCHMARK(BM_SaturationAllocation);

void BM_ActuatorModelStep(benchmark::State& state) {
  ActuatorModel model(kGeometry, 0.001);
  const Eigen::Vector3d cmd(1.0, -0.5, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(model.step(cmd));
}
BENCHMARK(BM_ActuatorModelStep);

void BM_OrthogonalProjectionStep(benchmark::State& state) {
  const EightPath path = EightPath::pathFollowing();
  const OrthogonalProjectionController ctrl;
  double s = 1.0;
  for (auto _ : state) {
    const Vec2 p = path.at(s).position + Vec2(0.05, -0.03);
    const auto out = ctrl.compute(p, path, s);
    benchmark::DoNotOptimize(out);
    s = out.s + 0.02;
  }
}
BENCHMARK(BM_OrthogonalProjectionStep);

void BM_VirtualVehicleStep(benchmark::State& state) {
  auto path = std::make_shared<EightPath>(EightPath::pathFollowing());
  VirtualVehicleController ctrl(path, Vec2(0.0, 0.0));
  double s = 0.0;
  for (auto _ : state) {
    const Vec2 p = path->at(s).position + Vec2(0.05, -0.03);
    benchmark::DoNotOptimize(ctrl.step(p, 0.02));
    s += 0.02;
  }
}
BENCHMARK(BM_VirtualVehicleStep);

void BM_RotationPd(benchmark::State& state) {
  const RotationPd pd;
  RotationPdInput in;
  in.theta_desired = 1.0;
  in.lower_bound = -3.0;
  in.upper_bound = 3.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pd.compute(in));
    in.theta += 1e-6;
  }
}
BENCHMARK(BM_RotationPd);

void BM_PathFollowerCycle(benchmark::State& state) {
  auto path = std::make_shared<EightPath>(EightPath::pathFollowing());
  PathFollowerParams params;
  params.orientation = OrientationMode::kCurvature;
  params.method = state.range(0) == 0 ? TranslationMethod::kOrthogonalProjection
                                      : TranslationMethod::kVirtualVehicle;
  PathFollower follower(path, Pose2{0.0, 0.0, 0.0}, kGeometry, params);
  double s = 0.0;
  for (auto _ : state) {
    const PathPoint pt = path->at(s);
    benchmark::DoNotOptimize(
        follower.step(Pose2{pt.position.x() + 0.02, pt.position.y(), 0.1}, 0.0, 0.02));
    s += 0.02;
  }
}
BENCHMARK(BM_PathFollowerCycle)->Arg(0)->Arg(1)->ArgName("vv");

}  // namespace

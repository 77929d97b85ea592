// The ch. 4.4 experiments in the middleware-free closed loop: kinematic model, identified
// actuator dynamics, wheel limit, thesis gains. These are the behaviours the demo reports.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "closed_loop_sim.hpp"
#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::tools {
namespace {

struct LoopRun {
  std::vector<CycleRecord> records;
  eval::PathMetrics metrics;
};

LoopRun runEight(core::TranslationMethod method, core::OrientationMode orientation, double seconds) {
  auto path = std::make_shared<core::EightPath>(core::EightPath::pathFollowing());
  ClosedLoopConfig cfg;
  cfg.follower.method = method;
  cfg.follower.orientation = orientation;
  cfg.start = {0.0, 0.0, 0.0};
  ClosedLoopSim sim(path, core::RobotGeometry::fieldPlayer(), cfg);
  LoopRun run;
  const int cycles = static_cast<int>(seconds / cfg.control_period);
  for (int i = 0; i < cycles; ++i) run.records.push_back(sim.step());
  run.metrics = sim.metrics();
  return run;
}

void expectWheelsWithinLimit(const LoopRun& run) {
  for (const CycleRecord& r : run.records) {
    ASSERT_LE(r.commanded_wheels.cwiseAbs().maxCoeff(), 1.9 + 1e-9) << "t = " << r.time;
    ASSERT_LE(r.actual_wheels.cwiseAbs().maxCoeff(), 1.9 + 1e-9) << "t = " << r.time;
  }
}

class ConstantOrientation : public ::testing::TestWithParam<core::TranslationMethod> {};

TEST_P(ConstantOrientation, EightPathWithinTheThesisBoundAndUnsaturated) {
  const LoopRun run = runEight(GetParam(), core::OrientationMode::kConstant, 32.0);
  // Thesis ch. 4.4 (real robot): max distance error < 0.26 m, wheels below 1.9 m/s.
  EXPECT_LT(run.metrics.maxDistanceError(), 0.26);
  EXPECT_LT(run.metrics.rmsDistanceError(), 0.1);
  EXPECT_LT(run.metrics.maxOrientationError(), 0.2);
  EXPECT_EQ(run.metrics.saturatedFraction(), 0.0);
  expectWheelsWithinLimit(run);
  // The robot really travelled the path: about v_d·t of arc length, two laps.
  double travelled = 0.0;
  for (std::size_t i = 1; i < run.records.size(); ++i) {
    travelled += (run.records[i].pose.position() - run.records[i - 1].pose.position()).norm();
  }
  EXPECT_NEAR(travelled, 32.0, 1.5);
}

INSTANTIATE_TEST_SUITE_P(Controllers, ConstantOrientation,
                         ::testing::Values(core::TranslationMethod::kOrthogonalProjection,
                                           core::TranslationMethod::kVirtualVehicle));

class DynamicOrientation : public ::testing::TestWithParam<core::TranslationMethod> {};

TEST_P(DynamicOrientation, SaturatesAtTheTurnsAndStillConverges) {
  const LoopRun run = runEight(GetParam(), core::OrientationMode::kCurvature, 32.0);
  // (4.29) asks for more than the wheels give at the sharp turns (thesis fig. 4.9(d)).
  EXPECT_GT(run.metrics.saturatedFraction(), 0.05);
  EXPECT_LT(run.metrics.saturatedFraction(), 0.5);
  expectWheelsWithinLimit(run);
  EXPECT_LT(run.metrics.maxDistanceError(), 0.3);
  // Between the saturated turns both errors shrink again: in every unsaturated stretch of
  // at least 1.5 s, the orientation error at its end is smaller than at its start and the
  // distance error is back near the path.
  int stretches = 0;
  std::size_t i = 0;
  while (i < run.records.size()) {
    if (run.records[i].saturated) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < run.records.size() && !run.records[j + 1].saturated) ++j;
    if (run.records[j].time - run.records[i].time >= 1.5) {
      ++stretches;
      EXPECT_LT(std::abs(run.records[j].orientation_error),
                std::abs(run.records[i].orientation_error))
          << "stretch from t = " << run.records[i].time;
      EXPECT_LT(std::abs(run.records[j].distance_error), 0.05)
          << "stretch ending at t = " << run.records[j].time;
    }
    i = j + 1;
  }
  EXPECT_GE(stretches, 4);
}

INSTANTIATE_TEST_SUITE_P(Controllers, DynamicOrientation,
                         ::testing::Values(core::TranslationMethod::kOrthogonalProjection,
                                           core::TranslationMethod::kVirtualVehicle));

TEST(ClosedLoopSim, ConvergesToALineFromAnOffsetStart) {
  auto path = std::make_shared<core::LinePath>(core::Vec2(-5.0, 0.0), core::Vec2(50.0, 0.0));
  ClosedLoopConfig cfg;
  cfg.start = {-4.0, 1.0, 0.5};
  cfg.follower.constant_orientation = 0.0;
  ClosedLoopSim sim(path, core::RobotGeometry::fieldPlayer(), cfg);
  CycleRecord last;
  for (int i = 0; i < 500; ++i) last = sim.step();
  EXPECT_LT(std::abs(last.distance_error), 1e-3);
  EXPECT_LT(std::abs(last.orientation_error), 0.05);
  EXPECT_NEAR(last.pose.x, -4.0 + 10.0, 1.5);  // about v_d · 10 s along the line
}

}  // namespace
}  // namespace omni::tools

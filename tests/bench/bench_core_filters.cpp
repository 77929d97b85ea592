// Per-call cost of the ball-tracking filters of ch. 6 (one predict + update of both axes).
#include <benchmark/benchmark.h>

#include "core/filters/ball_tracker.hpp"

namespace {

using namespace omni::core;

void BM_BallTrackerCycle(benchmark::State& state) {
  BallTrackerConfig cfg;
  cfg.kind = state.range(0) == 0 ? FilterKind::kKalman : FilterKind::kHInfinity;
  BallTracker tracker(cfg);
  Eigen::Vector2d ball(1.0, 2.0);
  for (auto _ : state) {
    tracker.predict(0.02);
    benchmark::DoNotOptimize(tracker.update(ball));
    ball.x() += 0.01;
  }
}
BENCHMARK(BM_BallTrackerCycle)->Arg(0)->Arg(1)->ArgName("hinf");

}  // namespace

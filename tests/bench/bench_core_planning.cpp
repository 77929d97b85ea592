// One planner query (potential field + grid with best-first escape, ch. 7.5) on an MSL field
// of 18 × 12 m with 8 obstacles at 10 cm cells, from a fixed seed of random worlds.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/planning/field_map.hpp"
#include "core/planning/grid_planner.hpp"

namespace {

using namespace omni::core;

std::vector<FieldMap> randomWorlds(int count) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(-7.5, 7.5), y(-4.5, 4.5);
  std::vector<FieldMap> worlds;
  while (static_cast<int>(worlds.size()) < count) {
    std::vector<CircleObstacle> obstacles;
    for (int i = 0; i < 8; ++i) obstacles.push_back({Vec2(x(rng), y(rng)), 0.30});
    worlds.emplace_back(kMslFieldLength, kMslFieldWidth, Vec2(8.0, 0.0), obstacles);
  }
  return worlds;
}

void BM_GridPlannerQuery(benchmark::State& state) {
  const auto worlds = randomWorlds(64);
  GridPlanner planner;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.plan(worlds[i % worlds.size()], Vec2(-8.0, 0.5)));
    ++i;
  }
}
BENCHMARK(BM_GridPlannerQuery)->Unit(benchmark::kMicrosecond);

}  // namespace

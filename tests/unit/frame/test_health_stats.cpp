// Health statistics: cycle-time mean, nearest-rank p99 and max over a rolling window, counters
// and the last error, checked on data whose statistics are known in closed form.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <thread>
#include <vector>

#include "frame/clock.hpp"
#include "frame/health_stats.hpp"

namespace omni::frame {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// 1..n in a scrambled but fixed order (i -> i * factor mod (n + 1) permutes 1..n when factor
// and n + 1 are coprime), so nothing depends on the samples arriving sorted.
std::vector<std::int64_t> scrambled(std::int64_t n, std::int64_t factor) {
  std::vector<std::int64_t> out;
  for (std::int64_t i = 1; i <= n; ++i) out.push_back((i * factor) % (n + 1));
  return out;
}

TEST(CycleWindow, OneToHundredHasKnownMeanP99AndMax) {
  CycleWindow w(100);
  const auto values = scrambled(100, 37);  // 101 is prime
  ASSERT_EQ(std::accumulate(values.begin(), values.end(), std::int64_t{0}), 5050);
  for (const auto v : values) w.add(v * kMs);
  const CycleSummary s = w.summary();
  EXPECT_EQ(s.cycles, 100u);
  EXPECT_DOUBLE_EQ(s.mean_ns, 50.5 * kMs);
  EXPECT_EQ(s.p99_ns, 99 * kMs);  // 99 of the 100 cycles take at most 99 ms
  EXPECT_EQ(s.max_ns, 100 * kMs);
}

TEST(CycleWindow, P99IsTheNearestRank) {
  CycleWindow w(1000);
  for (const auto v : scrambled(1000, 400)) w.add(v);  // 1001 = 7 * 11 * 13; 400 is coprime
  EXPECT_EQ(w.summary().p99_ns, 990);
  EXPECT_EQ(w.summary().max_ns, 1000);

  // Up to 1 % outliers do not move the p99; one more does.
  CycleWindow two(200);
  for (int i = 0; i < 198; ++i) two.add(10);
  two.add(500);
  two.add(500);
  EXPECT_EQ(two.summary().p99_ns, 10);
  EXPECT_EQ(two.summary().max_ns, 500);
  CycleWindow three(200);
  for (int i = 0; i < 197; ++i) three.add(10);
  for (int i = 0; i < 3; ++i) three.add(500);
  EXPECT_EQ(three.summary().p99_ns, 500);
}

TEST(CycleWindow, OnlyTheLastNCyclesCount) {
  CycleWindow w(10);
  for (std::int64_t v = 1; v <= 25; ++v) w.add(v);
  const CycleSummary s = w.summary();
  EXPECT_EQ(s.cycles, 10u);
  EXPECT_EQ(w.total(), 25u);
  EXPECT_DOUBLE_EQ(s.mean_ns, 20.5);  // 16..25
  EXPECT_EQ(s.max_ns, 25);
  EXPECT_EQ(s.p99_ns, 25);  // with 10 samples the 99th percentile is the largest

  // A slow cycle leaves the max once it has left the window.
  CycleWindow spike(3);
  spike.add(900);
  for (int i = 0; i < 3; ++i) spike.add(5);
  EXPECT_EQ(spike.summary().max_ns, 5);
}

TEST(CycleWindow, PartlyFilledAndEmpty) {
  CycleWindow w(500);
  EXPECT_EQ(w.summary().cycles, 0u);
  EXPECT_EQ(w.summary().max_ns, 0);
  EXPECT_DOUBLE_EQ(w.summary().mean_ns, 0.0);
  w.add(4);
  w.add(8);
  EXPECT_EQ(w.summary().cycles, 2u);
  EXPECT_DOUBLE_EQ(w.summary().mean_ns, 6.0);
  EXPECT_EQ(w.summary().p99_ns, 8);
}

TEST(CycleWindow, CountsCyclesOverBudget) {
  CycleWindow w(10);
  for (const std::int64_t v : {19, 20, 21, 35, 5}) w.add(v * kMs);
  EXPECT_EQ(w.summary(20 * kMs).over_budget, 2u);  // 20 ms itself is within budget
  EXPECT_EQ(w.summary().over_budget, 0u);
}

TEST(CycleWindow, RejectsBadArguments) {
  EXPECT_THROW(CycleWindow(0), std::invalid_argument);
  CycleWindow w(3);
  EXPECT_THROW(w.add(-1), std::invalid_argument);
}

TEST(HealthStats, SnapshotCarriesCyclesCountersAndTheLastError) {
  HealthStats h("robot_server", 100, 20 * kMs);
  for (std::int64_t v = 1; v <= 100; ++v) h.recordCycle(v * kMs / 4);  // 0.25 .. 25 ms
  h.count(kDroppedMessages);
  h.count(kDroppedMessages, 4);
  h.count(kInvalidMessages, 2);
  h.reportError(1'500 * kMs, "serial: checksum mismatch");
  h.reportError(2'000 * kMs, "serial: timeout");

  const HealthSnapshot s = h.snapshot(2'020 * kMs);
  EXPECT_EQ(s.process, "robot_server");
  EXPECT_EQ(s.stamp_ns, 2'020 * kMs);
  EXPECT_EQ(s.cycle.cycles, 100u);
  EXPECT_EQ(s.total_cycles, 100u);
  EXPECT_EQ(s.cycle.p99_ns, 99 * kMs / 4);
  EXPECT_EQ(s.cycle.max_ns, 25 * kMs);
  EXPECT_EQ(s.cycle.over_budget, 20u);  // 20.25 .. 25 ms
  EXPECT_EQ(s.cycle_budget_ns, 20 * kMs);
  EXPECT_EQ(s.counter(kDroppedMessages), 5u);
  EXPECT_EQ(s.counter(kInvalidMessages), 2u);
  EXPECT_EQ(s.counter("never_counted"), 0u);
  EXPECT_EQ(s.error_count, 2u);
  ASSERT_TRUE(s.last_error.has_value());
  EXPECT_EQ(s.last_error->time_ns, 2'000 * kMs);
  EXPECT_EQ(s.last_error->message, "serial: timeout");
}

TEST(HealthStats, FiguresKeepTheLatestFiniteValue) {
  HealthStats stats("tactics");
  stats.setValue("nmpc_solve_ms_p99", 3.5);
  stats.setValue("nmpc_solve_ms_p99", 2.25);
  stats.setValue("nmpc_solve_ms_p99", std::numeric_limits<double>::quiet_NaN());
  stats.setValue("other", std::numeric_limits<double>::infinity());
  const HealthSnapshot s = stats.snapshot(0);
  ASSERT_EQ(s.values.size(), 1u);
  EXPECT_DOUBLE_EQ(s.values.at("nmpc_solve_ms_p99"), 2.25);
}

TEST(HealthStats, NoErrorYet) {
  const HealthStats h("tactics");
  const HealthSnapshot s = h.snapshot(0);
  EXPECT_FALSE(s.last_error.has_value());
  EXPECT_EQ(s.error_count, 0u);
  EXPECT_TRUE(s.counters.empty());
  EXPECT_EQ(s.cycle_budget_ns, 20 * kMs);
}

TEST(HealthStats, CountersFromSeveralThreadsAddUp) {
  HealthStats h("environment_model");
  const auto work = [&h] {
    for (int i = 0; i < 10'000; ++i) {
      h.count(kDroppedMessages);
      h.recordCycle(i);
    }
  };
  std::thread a(work);
  std::thread b(work);
  a.join();
  b.join();
  const HealthSnapshot s = h.snapshot(0);
  EXPECT_EQ(s.counter(kDroppedMessages), 20'000u);
  EXPECT_EQ(s.total_cycles, 20'000u);
}

TEST(HealthStats, RejectsBadArguments) {
  EXPECT_THROW(HealthStats("x", 0), std::invalid_argument);
  EXPECT_THROW(HealthStats("x", 10, -1), std::invalid_argument);
  HealthStats h("x");
  EXPECT_THROW(h.recordCycle(-5), std::invalid_argument);
}

TEST(CycleTimer, RecordsTheTimeBetweenConstructionAndDestructionOnTheGivenClock) {
  HealthStats h("tactics");
  LockstepClock clock(100 * kMs);
  {
    const CycleTimer timer(h, clock);
    clock.advanceTo(112 * kMs);
  }
  {
    const CycleTimer timer(h, clock);  // no time passes
  }
  const CycleSummary s = h.snapshot(0).cycle;
  EXPECT_EQ(s.cycles, 2u);
  EXPECT_EQ(s.max_ns, 12 * kMs);
  EXPECT_DOUBLE_EQ(s.mean_ns, 6.0 * kMs);
}

TEST(CycleTimer, SteadyClockRecordsANonNegativeDuration) {
  HealthStats h("tactics");
  { const CycleTimer timer(h); }
  const CycleSummary s = h.snapshot(0).cycle;
  EXPECT_EQ(s.cycles, 1u);
  EXPECT_GE(s.max_ns, 0);
}

}  // namespace
}  // namespace omni::frame

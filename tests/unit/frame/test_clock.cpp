// The two time modes: the lockstep clock follows message times, never goes back and counts
// regressions; the realtime clock is monotonic and on the Unix time base; the mode comes from
// the config key time.mode.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "frame/clock.hpp"
#include "frame/frame_keys.hpp"

namespace omni::frame {
namespace {

constexpr std::int64_t kTick = 20'000'000;  // one 20 ms lockstep tick [ns]

TEST(LockstepClock, FollowsMessageTimes) {
  LockstepClock clock;
  EXPECT_EQ(clock.now(), 0);
  EXPECT_FALSE(clock.started());
  EXPECT_TRUE(clock.advanceTo(kTick));
  EXPECT_TRUE(clock.started());
  EXPECT_EQ(clock.now(), kTick);
  EXPECT_TRUE(clock.advanceTo(kTick));  // a second message of the same tick
  clock.observe(3 * kTick);
  EXPECT_EQ(clock.now(), 3 * kTick);
  EXPECT_EQ(clock.regressions(), 0u);
  EXPECT_FALSE(clock.lastRegression().has_value());
}

TEST(LockstepClock, NeverGoesBackAndCountsRegressions) {
  LockstepClock clock;
  clock.advanceTo(5 * kTick);
  EXPECT_FALSE(clock.advanceTo(4 * kTick));
  EXPECT_EQ(clock.now(), 5 * kTick);
  EXPECT_EQ(clock.regressions(), 1u);
  ASSERT_TRUE(clock.lastRegression().has_value());
  EXPECT_EQ(clock.lastRegression()->clock_ns, 5 * kTick);
  EXPECT_EQ(clock.lastRegression()->message_ns, 4 * kTick);
  clock.observe(-kTick);
  EXPECT_EQ(clock.now(), 5 * kTick);
  EXPECT_EQ(clock.regressions(), 2u);
  EXPECT_EQ(clock.lastRegression()->message_ns, -kTick);
}

TEST(LockstepClock, OverAnyStampSequenceTheTimeIsTheRunningMaximum) {
  LockstepClock clock;
  std::uint64_t state = 12345;
  std::int64_t running_max = 0;
  std::uint64_t expected_regressions = 0;
  for (int i = 0; i < 2000; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;  // LCG
    // Mostly forward, sometimes a late message from up to 5 ticks ago.
    const std::int64_t jump = static_cast<std::int64_t>((state >> 33) % 8) - 5;
    const std::int64_t stamp = running_max + jump * kTick;
    const std::int64_t before = clock.now();
    clock.observe(stamp);
    if (stamp < running_max) ++expected_regressions;
    running_max = std::max(running_max, stamp);
    EXPECT_GE(clock.now(), before);
    ASSERT_EQ(clock.now(), running_max) << i;
  }
  EXPECT_EQ(clock.regressions(), expected_regressions);
  EXPECT_GT(expected_regressions, 0u);
}

TEST(LockstepClock, RegressionHandlerGetsEachRegression) {
  LockstepClock clock(10 * kTick);
  std::vector<TimeRegression> seen;
  clock.onRegression([&seen](const TimeRegression& r) { seen.push_back(r); });
  clock.observe(9 * kTick);
  clock.observe(11 * kTick);
  clock.observe(10 * kTick);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].clock_ns, 10 * kTick);
  EXPECT_EQ(seen[0].message_ns, 9 * kTick);
  EXPECT_EQ(seen[1].clock_ns, 11 * kTick);
  EXPECT_EQ(seen[1].message_ns, 10 * kTick);
}

TEST(LockstepClock, ConcurrentObserversOnlyMoveItForward) {
  LockstepClock clock;
  const auto feed = [&clock](std::int64_t offset) {
    for (std::int64_t t = 0; t < 20'000; ++t) clock.observe(2 * t + offset);
  };
  std::thread a(feed, 0);
  std::thread b(feed, 1);
  a.join();
  b.join();
  EXPECT_EQ(clock.now(), 2 * 19'999 + 1);
}

TEST(RealtimeClock, IsMonotonicAndOnTheUnixTimeBase) {
  const RealtimeClock clock;
  std::int64_t previous = clock.now();
  for (int i = 0; i < 10'000; ++i) {
    const std::int64_t t = clock.now();
    ASSERT_GE(t, previous);
    previous = t;
  }
  // Same epoch as the message stamps (Unix time): within a minute of the system clock.
  const std::int64_t unix_now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count();
  EXPECT_LT(std::abs(clock.now() - unix_now), std::int64_t{60'000'000'000});
}

TEST(TimeMode, NamesAndFactory) {
  EXPECT_EQ(parseTimeMode("realtime"), TimeMode::Realtime);
  EXPECT_EQ(parseTimeMode("lockstep"), TimeMode::Lockstep);
  EXPECT_THROW(parseTimeMode("Lockstep"), std::invalid_argument);
  EXPECT_EQ(toString(TimeMode::Lockstep), "lockstep");
  EXPECT_NE(dynamic_cast<LockstepClock*>(makeClock(TimeMode::Lockstep).get()), nullptr);
  EXPECT_NE(dynamic_cast<RealtimeClock*>(makeClock(TimeMode::Realtime).get()), nullptr);
}

TEST(TimeMode, SelectedByTheConfigKey) {
  ConfigSchema schema;
  declareFrameKeys(schema, ServiceScope::Field);
  EXPECT_EQ(readFrameSettings(schema.defaults(), ServiceScope::Field).time_mode,
            TimeMode::Realtime);
  const Config lockstep = schema.parse("time:\n  mode: lockstep\n", "sim.yaml");
  EXPECT_EQ(readFrameSettings(lockstep, ServiceScope::Field).time_mode, TimeMode::Lockstep);
  try {
    schema.parse("time:\n  mode: fast\n", "sim.yaml");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "sim.yaml:2: time.mode: expected one of realtime|lockstep, got 'fast'");
  }
}

}  // namespace
}  // namespace omni::frame

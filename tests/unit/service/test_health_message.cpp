// The system/health message carries what a process's HealthStats hold: cycle statistics, the
// two standard counters, the last error, and every named counter and figure.

#include <gtest/gtest.h>

#include "frame/health_stats.hpp"
#include "service/health_publisher.hpp"

namespace omni::service {
namespace {

TEST(HealthMessage, CarriesEveryCounterAndFigureByName) {
  frame::HealthStats stats("tactics");
  stats.recordCycle(2'000'000);
  stats.count(frame::kInvalidMessages, 3);
  stats.count("nmpc_fallbacks", 2);
  stats.setValue("nmpc_solve_ms_p99", 4.5);
  stats.reportError(7, "solver failed");
  const msg::Health m = toHealthMessage(stats.snapshot(1'000), 1, 3);
  EXPECT_EQ(m.team(), 1);
  EXPECT_EQ(m.robot(), 3);
  EXPECT_EQ(m.process(), "tactics");
  EXPECT_EQ(m.stamp_ns(), 1'000);
  EXPECT_EQ(m.cycle_time().cycles(), 1u);
  EXPECT_EQ(m.invalid_messages(), 3u);
  EXPECT_EQ(m.last_error(), "solver failed");
  ASSERT_EQ(m.counters().size(), 2u);  // by name: invalid_messages, nmpc_fallbacks
  EXPECT_EQ(m.counters()[0].name(), frame::kInvalidMessages);
  EXPECT_EQ(m.counters()[0].value(), 3u);
  EXPECT_EQ(m.counters()[1].name(), "nmpc_fallbacks");
  EXPECT_EQ(m.counters()[1].value(), 2u);
  ASSERT_EQ(m.values().size(), 1u);
  EXPECT_EQ(m.values()[0].name(), "nmpc_solve_ms_p99");
  EXPECT_DOUBLE_EQ(m.values()[0].value(), 4.5);
}

}  // namespace
}  // namespace omni::service

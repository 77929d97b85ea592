#include <gtest/gtest.h>

#include <cmath>

#include "eval/path_metrics.hpp"

namespace omni::eval {
namespace {

TEST(PathMetrics, EmptyIsAllZero) {
  const PathMetrics m;
  for (const auto& [key, value] : m.summary()) EXPECT_EQ(value, 0.0) << key;
}

TEST(PathMetrics, MaxRmsAndFractionFromKnownSamples) {
  PathMetrics m;
  m.add(0.3, -0.4, 1.0, false);
  m.add(-0.4, 0.3, -1.9, true);
  EXPECT_DOUBLE_EQ(m.maxDistanceError(), 0.4);
  EXPECT_DOUBLE_EQ(m.maxOrientationError(), 0.4);
  EXPECT_NEAR(m.rmsDistanceError(), std::sqrt((0.09 + 0.16) / 2), 1e-15);
  EXPECT_NEAR(m.rmsOrientationError(), std::sqrt((0.16 + 0.09) / 2), 1e-15);
  EXPECT_DOUBLE_EQ(m.maxWheelSpeed(), 1.9);
  EXPECT_DOUBLE_EQ(m.saturatedFraction(), 0.5);
  const auto s = m.summary();
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].first, "max_distance_error_m");
  EXPECT_EQ(s[5].first, "saturated_fraction");
}

TEST(Percentiles, NearestRank) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  const Percentiles p = percentiles(v);
  EXPECT_DOUBLE_EQ(p.median, 50);
  EXPECT_DOUBLE_EQ(p.p90, 90);
  EXPECT_DOUBLE_EQ(p.p99, 99);
  EXPECT_DOUBLE_EQ(p.max, 100);
  EXPECT_DOUBLE_EQ(p.mean, 50.5);
  EXPECT_DOUBLE_EQ(percentiles({7.0}).p99, 7.0);
}

}  // namespace
}  // namespace omni::eval

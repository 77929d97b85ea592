// vision::checkFeatures: what makes a feature sample unusable.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "image_processor/feature_checks.hpp"

namespace omni::vision {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

msg::Vec2 vec(double x, double y) {
  msg::Vec2 v;
  v.x(x);
  v.y(y);
  return v;
}

msg::VisionFeatures sample() {
  msg::VisionFeatures f;
  f.robot(2);
  f.stamp_ns(20'000'000);
  msg::BallCandidate b;
  b.position(vec(1.0, 0.5));
  b.confidence(0.9);
  f.balls().push_back(b);
  msg::ObstacleCandidate o;
  o.position(vec(2.0, -1.0));
  o.width(0.5);
  o.confidence(0.0);
  f.obstacles().push_back(o);
  msg::LinePoint p;
  p.position(vec(-3.0, 0.0));
  p.confidence(1.0);
  f.line_points().push_back(p);
  return f;
}

TEST(FeatureChecks, AValidSampleIncludingTheConfidenceBoundsPasses) {
  EXPECT_EQ(checkFeatures(sample()), std::nullopt);
  EXPECT_EQ(checkFeatures(msg::VisionFeatures{}), std::nullopt);  // empty frame, stamp 0
}

TEST(FeatureChecks, NonFinitePositionsAreRejected) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    auto f = sample();
    f.balls()[0].position(vec(bad, 0.0));
    EXPECT_NE(checkFeatures(f), std::nullopt);
    f = sample();
    f.obstacles()[0].position(vec(0.0, bad));
    EXPECT_NE(checkFeatures(f), std::nullopt);
    f = sample();
    f.line_points()[0].position(vec(bad, bad));
    EXPECT_NE(checkFeatures(f), std::nullopt);
  }
}

TEST(FeatureChecks, ConfidenceOutsideTheUnitIntervalIsRejected) {
  for (const double bad : {-0.01, 1.01, kNaN, kInf}) {
    auto f = sample();
    f.balls()[0].confidence(bad);
    EXPECT_NE(checkFeatures(f), std::nullopt) << bad;
    f = sample();
    f.obstacles()[0].confidence(bad);
    EXPECT_NE(checkFeatures(f), std::nullopt) << bad;
    f = sample();
    f.line_points()[0].confidence(bad);
    EXPECT_NE(checkFeatures(f), std::nullopt) << bad;
  }
}

TEST(FeatureChecks, BadWidthsAndNegativeStampsAreRejected) {
  for (const double bad : {-0.1, kNaN, kInf}) {
    auto f = sample();
    f.obstacles()[0].width(bad);
    EXPECT_NE(checkFeatures(f), std::nullopt) << bad;
  }
  auto f = sample();
  f.stamp_ns(-1);
  EXPECT_NE(checkFeatures(f), std::nullopt);
}

TEST(FeatureChecks, TheReasonNamesTheCandidate) {
  auto f = sample();
  f.balls().push_back(f.balls()[0]);
  f.balls()[1].confidence(2.0);
  const auto why = checkFeatures(f);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("ball 1"), std::string::npos) << *why;
}

}  // namespace
}  // namespace omni::vision

// ImageProcessor: validation, staleness and the confidence threshold, without DDS; and its
// configuration section against deploy/config/robot.yaml.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "frame/cli.hpp"
#include "image_processor/image_processor.hpp"
#include "image_processor/image_processor_config.hpp"

namespace omni::image_processor {
namespace {

msg::Vec2 vec(double x, double y) {
  msg::Vec2 v;
  v.x(x);
  v.y(y);
  return v;
}

msg::VisionFeatures frameAt(std::int64_t stamp_ns, int robot = 3) {
  msg::VisionFeatures f;
  f.robot(static_cast<std::uint8_t>(robot));
  f.seq(static_cast<std::uint32_t>(stamp_ns / 20'000'000));
  f.stamp_ns(stamp_ns);
  for (const double c : {0.0, 0.3, 0.6, 1.0}) {
    msg::BallCandidate b;
    b.position(vec(c, 1.0));
    b.confidence(c);
    f.balls().push_back(b);
    msg::ObstacleCandidate o;
    o.position(vec(2.0, c));
    o.width(0.5);
    o.confidence(c);
    f.obstacles().push_back(o);
    msg::LinePoint p;
    p.position(vec(-1.0, c));
    p.confidence(c);
    f.line_points().push_back(p);
  }
  return f;
}

std::uint64_t counter(const frame::HealthStats& h, std::string_view name) {
  return h.snapshot(0).counter(name);
}

TEST(ImageProcessor, PassesAValidFrameThroughUnchangedByDefault) {
  frame::HealthStats health("image_processor");
  ImageProcessor processor({.robot = 3, .min_confidence = 0.0}, health);
  const msg::VisionFeatures in = frameAt(40'000'000);
  const auto out = processor.step(in);
  ASSERT_TRUE(out.features.has_value());
  EXPECT_FALSE(out.rejected.has_value());
  EXPECT_EQ(out.features->robot(), 3);
  EXPECT_EQ(out.features->seq(), in.seq());
  EXPECT_EQ(out.features->stamp_ns(), in.stamp_ns());
  EXPECT_EQ(out.features->balls().size(), 4U);  // confidence 0 is kept at threshold 0
  EXPECT_EQ(out.features->obstacles().size(), 4U);
  EXPECT_EQ(out.features->line_points().size(), 4U);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 0U);
}

TEST(ImageProcessor, DropsCandidatesBelowTheThresholdAndKeepsThoseAtIt) {
  frame::HealthStats health("image_processor");
  ImageProcessor processor({.robot = 3, .min_confidence = 0.6}, health);
  const auto out = processor.step(frameAt(0));
  ASSERT_TRUE(out.features.has_value());
  ASSERT_EQ(out.features->balls().size(), 2U);
  EXPECT_DOUBLE_EQ(out.features->balls()[0].confidence(), 0.6);
  EXPECT_DOUBLE_EQ(out.features->balls()[1].confidence(), 1.0);
  EXPECT_DOUBLE_EQ(out.features->balls()[1].position().x(), 1.0);
  EXPECT_EQ(out.features->obstacles().size(), 2U);
  EXPECT_EQ(out.features->line_points().size(), 2U);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
}

TEST(ImageProcessor, InvalidFramesAreDroppedCountedAndLeaveTheStateAlone) {
  frame::HealthStats health("image_processor");
  ImageProcessor processor({.robot = 3, .min_confidence = 0.0}, health);
  ASSERT_TRUE(processor.step(frameAt(20'000'000)).features);

  auto nan_ball = frameAt(100'000'000);
  nan_ball.balls()[1].position(vec(std::numeric_limits<double>::quiet_NaN(), 0.0));
  auto bad_confidence = frameAt(100'000'000);
  bad_confidence.obstacles()[2].confidence(1.5);
  const msg::VisionFeatures other_robot = frameAt(100'000'000, 4);
  for (const auto& bad : {nan_ball, bad_confidence, other_robot}) {
    const auto out = processor.step(bad);
    EXPECT_FALSE(out.features.has_value());
    EXPECT_TRUE(out.rejected.has_value());
  }
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 3U);
  // The rejected frames did not move the stamp: an earlier valid one still passes.
  EXPECT_TRUE(processor.step(frameAt(40'000'000)).features);
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 0U);
}

TEST(ImageProcessor, FramesNotNewerThanTheLastAreDroppedAsStale) {
  frame::HealthStats health("image_processor");
  ImageProcessor processor({.robot = 3, .min_confidence = 0.0}, health);
  ASSERT_TRUE(processor.step(frameAt(40'000'000)).features);
  EXPECT_FALSE(processor.step(frameAt(40'000'000)).features);  // duplicate
  EXPECT_FALSE(processor.step(frameAt(20'000'000)).features);  // reordered
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 2U);
  EXPECT_TRUE(processor.step(frameAt(60'000'000)).features);
}

TEST(ImageProcessor, RejectsBadParameters) {
  frame::HealthStats health("image_processor");
  EXPECT_THROW(ImageProcessor({.robot = 0, .min_confidence = 0.0}, health), std::invalid_argument);
  EXPECT_THROW(ImageProcessor({.robot = 3, .min_confidence = 1.5}, health), std::invalid_argument);
}

frame::ServiceSpec spec() {
  frame::ServiceSpec s("image_processor", "test");
  s.declare_config = declareConfig;
  return s;
}

TEST(ImageProcessorConfig, TheExampleConfigIsAcceptedAndReadAsDocumented) {
  const frame::Config c =
      frame::serviceSchema(spec()).load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml");
  const auto params = paramsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
  EXPECT_EQ(params.robot, 2);
  EXPECT_DOUBLE_EQ(params.min_confidence, 0.0);
}

TEST(ImageProcessorConfig, TheThresholdIsRangeChecked) {
  const frame::ConfigSchema schema = frame::serviceSchema(spec());
  const frame::Config c =
      schema.defaults({{"robot", "1"}, {"image_processor.min_confidence", "0.25"}});
  EXPECT_DOUBLE_EQ(
      paramsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot)).min_confidence,
      0.25);
  EXPECT_THROW(schema.defaults({{"robot", "1"}, {"image_processor.min_confidence", "2"}}),
               frame::ConfigError);
}

}  // namespace
}  // namespace omni::image_processor

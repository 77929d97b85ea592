// ImageServer --sim: own robot's features relayed with their tick (features first), other
// robots ignored, validation, and the pairing of the two field-domain streams whatever their
// arrival order; without DDS.

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "frame/cli.hpp"
#include "image_server/image_server.hpp"
#include "image_server/image_server_config.hpp"

namespace omni::image_server {
namespace {

constexpr std::int64_t kTickNs = 20'000'000;

msg::SimTick tick(std::uint64_t k) {
  msg::SimTick t;
  t.tick(k);
  t.sim_time_ns(static_cast<std::int64_t>(k) * kTickNs);
  return t;
}

msg::SimSensing sensing(std::uint64_t k, int team = 1, int robot = 4, double ball_x = 1.0) {
  msg::SimSensing s;
  s.team(static_cast<std::uint8_t>(team));
  s.robot(static_cast<std::uint8_t>(robot));
  s.tick(k);
  msg::VisionFeatures f;
  f.robot(0);         // the simulator's inner fields are not trusted
  f.stamp_ns(12345);  // the tick's time replaces it
  msg::BallCandidate b;
  msg::Vec2 p;
  p.x(ball_x);
  p.y(-0.5);
  b.position(p);
  b.confidence(0.8);
  f.balls().push_back(b);
  s.features(f);
  return s;
}

std::uint64_t counter(const frame::HealthStats& h, std::string_view name) {
  return h.snapshot(0).counter(name);
}

struct Fixture : ::testing::Test {
  frame::HealthStats health{"image_server"};
  ImageServer server{{.team = 1, .robot = 4, .camera_clock = {}}, health};
};

using ImageServerTest = Fixture;

void expectFrame(const RelayedFrame& f, std::uint64_t k, bool with_features) {
  EXPECT_EQ(f.tick.tick(), k);
  EXPECT_EQ(f.tick.sim_time_ns(), static_cast<std::int64_t>(k) * kTickNs);
  ASSERT_EQ(f.features.has_value(), with_features) << "tick " << k;
  if (with_features) {
    EXPECT_EQ(f.features->robot(), 4);
    EXPECT_EQ(f.features->stamp_ns(), static_cast<std::int64_t>(k) * kTickNs);
    EXPECT_EQ(f.features->seq(), static_cast<std::uint32_t>(k));
  }
}

TEST_F(ImageServerTest, SensingThenTickRelaysTheFeaturesWithTheTick) {
  EXPECT_TRUE(server.onSensing(sensing(7)).frames.empty());
  const auto out = server.onTick(tick(7));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 7, true);
  ASSERT_EQ(out.frames[0].features->balls().size(), 1U);
  EXPECT_DOUBLE_EQ(out.frames[0].features->balls()[0].position().x(), 1.0);
  EXPECT_DOUBLE_EQ(out.frames[0].features->balls()[0].confidence(), 0.8);
}

TEST(ImageServerRealtime, TheCameraClockStampsTheFeaturesAndTheTickKeepsItsSimulatedTime) {
  frame::HealthStats health{"image_server"};
  std::int64_t camera_now = 1'700'000'000'000'000'000;
  ImageServer server({.team = 1, .robot = 4, .camera_clock = [&camera_now] { return camera_now; }}, health);
  EXPECT_TRUE(server.onSensing(sensing(7)).frames.empty());
  camera_now += 3'000'000;  // the frame is relayed 3 ms later: the relay time is its stamp
  const auto out = server.onTick(tick(7));
  ASSERT_EQ(out.frames.size(), 1U);
  ASSERT_TRUE(out.frames[0].features.has_value());
  EXPECT_EQ(out.frames[0].features->stamp_ns(), camera_now);
  EXPECT_EQ(out.frames[0].features->seq(), 7U);
  EXPECT_EQ(out.frames[0].tick.sim_time_ns(), 7 * kTickNs);
}

TEST_F(ImageServerTest, TickThenSensingHoldsTheTickUntilItsFeaturesCome) {
  EXPECT_TRUE(server.onTick(tick(3)).frames.empty());
  const auto out = server.onSensing(sensing(3));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 3, true);
}

TEST_F(ImageServerTest, OtherRobotsAreIgnoredWithoutBeingCounted) {
  EXPECT_TRUE(server.onSensing(sensing(5, 0, 4)).frames.empty());  // same number, other team
  EXPECT_TRUE(server.onSensing(sensing(5, 1, 3)).frames.empty());  // same team, other robot
  EXPECT_FALSE(server.onSensing(sensing(5, 1, 3)).rejected.has_value());
  EXPECT_TRUE(server.onTick(tick(5)).frames.empty());  // still waiting for its own features
  const auto out = server.onSensing(sensing(5));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 5, true);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 0U);
}

TEST_F(ImageServerTest, InvalidFeaturesAreDroppedAndCounted) {
  auto nan = sensing(1);
  nan.features().balls()[0].position().x(std::numeric_limits<double>::quiet_NaN());
  auto confidence = sensing(1);
  confidence.features().balls()[0].confidence(1.2);
  for (const auto& bad : {nan, confidence}) {
    const auto out = server.onSensing(bad);
    EXPECT_TRUE(out.frames.empty());
    EXPECT_TRUE(out.rejected.has_value());
  }
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 2U);
  // Nothing was stored: tick 1 waits, and goes out alone when tick 2 comes.
  EXPECT_TRUE(server.onTick(tick(1)).frames.empty());
  const auto out = server.onTick(tick(2));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 1, false);
  EXPECT_EQ(counter(health, kTicksWithoutFeatures), 1U);
}

TEST_F(ImageServerTest, AHeldTickGoesOutAloneWhenNewerFeaturesArrive) {
  EXPECT_TRUE(server.onTick(tick(10)).frames.empty());
  const auto out = server.onSensing(sensing(11));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 10, false);
  const auto next = server.onTick(tick(11));
  ASSERT_EQ(next.frames.size(), 1U);
  expectFrame(next.frames[0], 11, true);
  EXPECT_EQ(counter(health, kTicksWithoutFeatures), 1U);
}

TEST_F(ImageServerTest, ATickOlderThanTheHeldFeaturesGoesOutAlone) {
  EXPECT_TRUE(server.onSensing(sensing(9)).frames.empty());
  const auto out = server.onTick(tick(8));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 8, false);
  const auto next = server.onTick(tick(9));
  ASSERT_EQ(next.frames.size(), 1U);
  expectFrame(next.frames[0], 9, true);
}

TEST_F(ImageServerTest, StaleSensingAndRepeatedTicksAreDroppedAndCounted) {
  server.onSensing(sensing(4));
  ASSERT_EQ(server.onTick(tick(4)).frames.size(), 1U);
  EXPECT_TRUE(server.onSensing(sensing(4)).frames.empty());  // its tick is gone
  EXPECT_TRUE(server.onSensing(sensing(2)).frames.empty());
  EXPECT_TRUE(server.onTick(tick(4)).frames.empty());  // transient-local repeat
  EXPECT_TRUE(server.onTick(tick(3)).frames.empty());
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 4U);
  server.onSensing(sensing(5));
  const auto out = server.onTick(tick(5));
  ASSERT_EQ(out.frames.size(), 1U);
  expectFrame(out.frames[0], 5, true);
}

TEST_F(ImageServerTest, FeaturesWhoseTickNeverCameAreDroppedAndCounted) {
  server.onSensing(sensing(6));
  const auto out = server.onTick(tick(7));  // tick 6 skipped
  EXPECT_TRUE(out.frames.empty());
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 1U);
  ASSERT_EQ(server.onSensing(sensing(7)).frames.size(), 1U);
}

TEST_F(ImageServerTest, ATickWhoseTimeGoesBackIsInvalid) {
  server.onSensing(sensing(2));
  ASSERT_EQ(server.onTick(tick(2)).frames.size(), 1U);
  auto back = tick(3);
  back.sim_time_ns(kTickNs);
  EXPECT_TRUE(server.onTick(back).frames.empty());
  auto negative = tick(3);
  negative.sim_time_ns(-1);
  EXPECT_TRUE(server.onTick(negative).frames.empty());
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 2U);
}

TEST_F(ImageServerTest, EveryTickIsRelayedOnceInOrderWhateverTheArrivalOrder) {
  std::vector<RelayedFrame> relayed;
  const auto collect = [&relayed](ImageServerResult r) {
    for (auto& f : r.frames) relayed.push_back(std::move(f));
  };
  for (std::uint64_t k = 0; k < 100; ++k) {
    // Other robots' samples interleave; the own pair arrives in either order.
    collect(server.onSensing(sensing(k, 0, 4)));
    if (k % 3 == 0) {
      collect(server.onTick(tick(k)));
      collect(server.onSensing(sensing(k)));
    } else {
      collect(server.onSensing(sensing(k)));
      collect(server.onTick(tick(k)));
    }
    collect(server.onSensing(sensing(k, 1, 1)));
  }
  ASSERT_EQ(relayed.size(), 100U);
  for (std::uint64_t k = 0; k < 100; ++k) expectFrame(relayed[k], k, true);
  EXPECT_EQ(counter(health, kTicksWithoutFeatures), 0U);
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 0U);
}

TEST(ImageServerParams, AreChecked) {
  frame::HealthStats health("image_server");
  EXPECT_THROW(ImageServer({.team = 2, .robot = 1, .camera_clock = {}}, health), std::invalid_argument);
  EXPECT_THROW(ImageServer({.team = 0, .robot = 9, .camera_clock = {}}, health), std::invalid_argument);
}

frame::ServiceSpec spec() {
  frame::ServiceSpec s("image_server", "test");
  s.declare_config = declareConfig;
  return s;
}

TEST(ImageServerConfig, TheExampleConfigIsAcceptedAndOnlySimIsASource) {
  const frame::ConfigSchema schema = frame::serviceSchema(spec());
  const frame::Config c =
      schema.load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml", {{"team.slot", "1"}});
  EXPECT_EQ(c.get<std::string>("image_server.source"), "sim");
  const auto params = paramsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
  EXPECT_EQ(params.team, 1);
  EXPECT_EQ(params.robot, 2);
  EXPECT_THROW(schema.defaults({{"robot", "1"}, {"image_server.source", "v4l"}}),
               frame::ConfigError);
}

}  // namespace
}  // namespace omni::image_server

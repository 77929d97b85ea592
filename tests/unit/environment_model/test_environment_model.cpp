// EnvironmentModel: one world model per vision frame with the odometry pose at the frame's
// stamp, ball tracking in the world frame while the robot moves, validation, expiry, gating,
// re-acquisition and obstacles; without DDS.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "environment_model/environment_model.hpp"

namespace omni::environment_model {
namespace {

constexpr std::int64_t kTick = 20'000'000;
constexpr int kRobot = 2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

msg::Vec2 vec(const core::Vec2& v) {
  msg::Vec2 m;
  m.x(v.x());
  m.y(v.y());
  return m;
}

msg::Odometry odometry(std::int64_t k, const core::Pose2& d, int robot = kRobot) {
  msg::Odometry o;
  o.robot(static_cast<std::uint8_t>(robot));
  o.seq(static_cast<std::uint32_t>(k));
  o.stamp_ns(k * kTick);
  o.interval_ns(kTick);
  o.wheel_speeds({0.1, -0.2, 0.3});
  msg::Pose2D p;
  p.x(d.x);
  p.y(d.y);
  p.theta(d.theta);
  o.increment(p);
  return o;
}

struct Candidate {
  core::Vec2 position;  // robot frame
  double confidence = 0.9;
};

msg::VisionFeatures features(std::int64_t k, const std::vector<Candidate>& balls,
                             int robot = kRobot) {
  msg::VisionFeatures f;
  f.robot(static_cast<std::uint8_t>(robot));
  f.seq(static_cast<std::uint32_t>(k));
  f.stamp_ns(k * kTick);
  for (const Candidate& c : balls) {
    msg::BallCandidate b;
    b.position(vec(c.position));
    b.confidence(c.confidence);
    f.balls().push_back(b);
  }
  return f;
}

core::Vec2 position(const msg::BallEstimate& b) { return {b.position().x(), b.position().y()}; }
core::Vec2 velocity(const msg::BallEstimate& b) { return {b.velocity().x(), b.velocity().y()}; }

std::uint64_t counter(const frame::HealthStats& h, std::string_view name) {
  return h.snapshot(0).counter(name);
}

EnvironmentModelParams params(core::FilterKind kind = core::FilterKind::kHInfinity) {
  EnvironmentModelParams p;
  p.team = 1;
  p.robot = kRobot;
  p.start_pose = {-2.0, 1.0, 0.3};
  p.ball.tracker.kind = kind;
  return p;
}

// The increment per tick of a robot translating (0.8, 0.3) m/s in its frame and turning at
// 1.5 rad/s: it drives a spiralling loop while spinning.
const core::Pose2 kIncrement{0.016, 0.006, 0.03};

class BallInWorldFrame : public ::testing::TestWithParam<core::FilterKind> {};

// Lockstep order per tick k: the frame of tick k (answered with world model k), then the
// odometry of tick k (the board's answer to the drive command of tick k). The robot is moving
// from the start (the first odometry, stamped 0, already covers one increment), so the frame's
// pose is the latest odometry continued by one increment: exact for a constant twist.
TEST_P(BallInWorldFrame, AStaticBallStaysPutWhileTheRobotMovesAndRotates) {
  frame::HealthStats health("environment_model");
  EnvironmentModel model(params(GetParam()), health);
  const core::Vec2 ball{1.5, 2.0};
  core::Pose2 truth = params().start_pose.compose(kIncrement);
  model.step(odometry(0, kIncrement));
  for (std::int64_t k = 1; k <= 300; ++k) {
    truth = truth.compose(kIncrement);
    const msg::VisionFeatures f = features(k, {{truth.toLocal(ball), 0.9}});
    std::optional<msg::WorldModel> w;
    if (k % 3 == 0) {
      // The odometry first (realtime can deliver it so): the pose at the stamp is integrated.
      EXPECT_FALSE(model.step(odometry(k, kIncrement)).world.has_value());
      w = model.step(f).world;
    } else {
      w = model.step(f).world;
      EXPECT_FALSE(model.step(odometry(k, kIncrement)).world.has_value());
    }
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(w->stamp_ns(), k * kTick);
    EXPECT_NEAR(w->pose().pose().x(), truth.x, 1e-9);
    EXPECT_NEAR(w->pose().pose().y(), truth.y, 1e-9);
    EXPECT_NEAR(core::angleDiff(w->pose().pose().theta(), truth.theta), 0.0, 1e-9);
    ASSERT_TRUE(w->ball().valid()) << k;
    EXPECT_NEAR((position(w->ball()) - ball).norm(), 0.0, 1e-9) << k;
    EXPECT_NEAR(velocity(w->ball()).norm(), 0.0, 1e-9) << k;
    EXPECT_DOUBLE_EQ(w->ball().confidence(), 0.9);
  }
  // 300 ticks turned the robot by 9 rad: 1.4 turns on a circle of 0.57 m radius.
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 0U);
}

TEST_P(BallInWorldFrame, ARollingBallIsTrackedWithItsVelocity) {
  frame::HealthStats health("environment_model");
  EnvironmentModel model(params(GetParam()), health);
  const core::Vec2 start{0.0, -1.0};
  const core::Vec2 v{0.6, 0.4};
  core::Pose2 truth = params().start_pose.compose(kIncrement);
  model.step(odometry(0, kIncrement));
  msg::WorldModel w;
  for (std::int64_t k = 1; k <= 250; ++k) {
    truth = truth.compose(kIncrement);
    const core::Vec2 ball = start + v * (static_cast<double>(k) * 0.02);
    w = *model.step(features(k, {{truth.toLocal(ball), 0.8}})).world;
    model.step(odometry(k, kIncrement));
  }
  const core::Vec2 ball_now = start + v * 5.0;
  EXPECT_NEAR((position(w.ball()) - ball_now).norm(), 0.0, 0.02);
  EXPECT_NEAR((velocity(w.ball()) - v).norm(), 0.0, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Filters, BallInWorldFrame,
                         ::testing::Values(core::FilterKind::kHInfinity,
                                           core::FilterKind::kKalman));

TEST(EnvironmentModel, HInfinityConditionViolationsAreCounted) {
  for (const auto kind : {core::FilterKind::kHInfinity, core::FilterKind::kKalman}) {
    frame::HealthStats health("environment_model");
    EnvironmentModel model(params(kind), health);
    for (std::int64_t k = 1; k <= 50; ++k) {
      model.step(features(k, {{{1.0 + 0.01 * static_cast<double>(k % 3), 0.5}, 0.9}}));
      model.step(odometry(k, {}));
    }
    // The thesis' H∞ parameters violate the existence condition at 20 ms during the first
    // second (core/filters/hinf_filter.hpp); the Kalman filter has no such condition.
    if (kind == core::FilterKind::kHInfinity) {
      EXPECT_GT(counter(health, kHinfConditionViolations), 0U);
    } else {
      EXPECT_EQ(counter(health, kHinfConditionViolations), 0U);
    }
  }
}

TEST(EnvironmentModel, TheWorldModelCarriesIdentityStampAndCovariance) {
  frame::HealthStats health("environment_model");
  EnvironmentModel model(params(), health);
  for (std::int64_t k = 1; k <= 10; ++k) model.step(odometry(k, {0.02, 0.0, 0.0}));
  const msg::WorldModel w = *model.step(features(10, {})).world;
  EXPECT_EQ(w.team(), 1);
  EXPECT_EQ(w.robot(), kRobot);
  EXPECT_EQ(w.stamp_ns(), 10 * kTick);
  EXPECT_FALSE(w.ball().valid());
  EXPECT_TRUE(w.obstacles().empty());
  const Eigen::Matrix3d& cov = model.odometry().covariance();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(w.pose().covariance()[static_cast<std::size_t>(3 * r + c)], cov(r, c));
    }
  }
  EXPECT_GT(cov(0, 0), 0.0);
  // Extrapolated one tick further, the covariance has grown by that tick's motion.
  const msg::WorldModel ahead = *model.step(features(11, {})).world;
  EXPECT_GT(ahead.pose().covariance()[0], w.pose().covariance()[0]);
}

TEST(EnvironmentModel, TheFramesPoseIsInterpolatedOrExtrapolatedFromTheOdometry) {
  frame::HealthStats health("environment_model");
  auto p = params();
  p.start_pose = {1.0, 0.0, 0.0};
  EnvironmentModel model(p, health);
  // Before any odometry: the start pose.
  auto w = *model.step(features(1, {})).world;
  EXPECT_DOUBLE_EQ(w.pose().pose().x(), 1.0);
  // The board's first line after its initialisation: no interval, no motion; a repeat of it
  // at the same stamp is accepted too.
  EXPECT_FALSE(model.step(odometry(2, {}, kRobot)).rejected.has_value());
  auto first = odometry(2, {});
  first.interval_ns(0);
  first.seq(3);
  EXPECT_FALSE(model.step(first).rejected.has_value());
  first.seq(4);
  EXPECT_FALSE(model.step(first).rejected.has_value());
  for (std::int64_t k = 3; k <= 6; ++k) model.step(odometry(k, {0.02, 0.0, 0.0}));  // 1 m/s
  // Within the odometry: interpolated between ticks 4 and 5.
  auto f = features(4, {});
  f.stamp_ns(4 * kTick + kTick / 2);
  w = *model.step(f).world;
  EXPECT_NEAR(w.pose().pose().x(), 1.0 + 0.02 * 2.5, 1e-12);
  // Newer than the odometry: the latest rate continued, 2 ticks ahead.
  w = *model.step(features(8, {})).world;
  EXPECT_NEAR(w.pose().pose().x(), 1.0 + 0.02 * 6, 1e-12);
  // At most 100 ms ahead.
  w = *model.step(features(50, {})).world;
  EXPECT_NEAR(w.pose().pose().x(), 1.0 + 0.08 + 0.1, 1e-12);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
  EXPECT_EQ(counter(health, kOdometryLost), 0U);
}

TEST(EnvironmentModel, InvalidInputsAreDroppedCountedAndChangeNothing) {
  frame::HealthStats clean_health("environment_model");
  frame::HealthStats health("environment_model");
  EnvironmentModel clean(params(), clean_health);
  EnvironmentModel model(params(), health);
  core::Pose2 truth = params().start_pose;
  const core::Vec2 ball{0.5, 0.5};

  std::vector<msg::Odometry> bad_odometry;
  {
    auto o = odometry(0, {kNaN, 0.0, 0.0});
    bad_odometry.push_back(o);
    o = odometry(0, kIncrement);
    o.wheel_speeds()[1] = std::numeric_limits<double>::infinity();
    bad_odometry.push_back(o);
    bad_odometry.push_back(odometry(0, kIncrement, kRobot + 1));
    o = odometry(0, kIncrement);
    o.interval_ns(-kTick);
    bad_odometry.push_back(o);
    o = odometry(0, kIncrement);
    o.interval_ns(0);  // motion in no time
    bad_odometry.push_back(o);
    bad_odometry.push_back(odometry(0, {1.0, 0.0, 0.0}));  // 50 m/s
    bad_odometry.push_back(odometry(0, {0.0, 0.0, 2.0}));  // 100 rad/s
  }
  std::uint64_t invalid = 0;
  std::uint64_t dropped = 0;
  for (std::int64_t k = 1; k <= 60; ++k) {
    truth = truth.compose(kIncrement);
    const msg::VisionFeatures f = features(k, {{truth.toLocal(ball), 0.7}});
    const auto expected = clean.step(f).world;
    const auto got = model.step(f).world;
    ASSERT_TRUE(expected && got);
    EXPECT_EQ(got->pose().pose().x(), expected->pose().pose().x());
    EXPECT_EQ(got->pose().pose().y(), expected->pose().pose().y());
    EXPECT_EQ(got->pose().pose().theta(), expected->pose().pose().theta());
    EXPECT_EQ(got->pose().covariance(), expected->pose().covariance());
    EXPECT_EQ(got->ball().valid(), expected->ball().valid());
    EXPECT_EQ(got->ball().position().x(), expected->ball().position().x());
    EXPECT_EQ(got->ball().position().y(), expected->ball().position().y());
    EXPECT_EQ(got->ball().velocity().x(), expected->ball().velocity().x());
    EXPECT_EQ(got->ball().confidence(), expected->ball().confidence());
    if (k % 10 == 5) {
      auto nan_ball = features(k + 1, {{{kNaN, 1.0}, 0.5}});
      auto confidence = features(k + 1, {{{1.0, 1.0}, 1.5}});
      auto other_robot = features(k + 1, {{{1.0, 1.0}, 0.5}}, kRobot + 1);
      for (const auto& bad : {nan_ball, confidence, other_robot}) {
        const auto r = model.step(bad);
        EXPECT_FALSE(r.world.has_value());
        EXPECT_TRUE(r.rejected.has_value());
        ++invalid;
      }
      EXPECT_TRUE(model.step(features(k, {{{1.0, 1.0}, 0.5}})).rejected);  // not newer: stale
      ++dropped;
    }
    clean.step(odometry(k, kIncrement));
    model.step(odometry(k, kIncrement));
    if (k % 10 == 7) {
      for (auto bad : bad_odometry) {
        bad.seq(static_cast<std::uint32_t>(k + 1));
        bad.stamp_ns(k * kTick + kTick / 2);  // newer: the stamp is not what is wrong
        EXPECT_TRUE(model.step(bad).rejected.has_value());
        ++invalid;
      }
      // Time going back, and a second motion at the same stamp.
      EXPECT_TRUE(model.step(odometry(k - 1, kIncrement)).rejected.has_value());
      EXPECT_TRUE(model.step(odometry(k, kIncrement)).rejected.has_value());
      invalid += 2;
    }
  }
  EXPECT_EQ(counter(health, frame::kInvalidMessages), invalid);
  EXPECT_EQ(counter(health, frame::kDroppedMessages), dropped);
  EXPECT_EQ(counter(health, kOdometryLost), 0U);
  EXPECT_EQ(counter(clean_health, frame::kInvalidMessages), 0U);
}

TEST(EnvironmentModel, OdometrySeqGapsAreCounted) {
  frame::HealthStats health("environment_model");
  EnvironmentModel model(params(), health);
  model.step(odometry(1, {}));
  model.step(odometry(2, {}));
  model.step(odometry(6, {}));  // 3, 4 and 5 never came
  EXPECT_EQ(counter(health, kOdometryLost), 3U);
  auto restarted = odometry(7, {});
  restarted.seq(0);  // robot_server restarted: no gap to count
  model.step(restarted);
  EXPECT_EQ(counter(health, kOdometryLost), 3U);
  EXPECT_EQ(counter(health, frame::kInvalidMessages), 0U);
}

TEST(EnvironmentModel, TheBallExpiresAfterTheTimeoutWithDecayingConfidence) {
  frame::HealthStats health("environment_model");
  auto p = params();
  p.start_pose = {};
  p.ball.timeout_s = 1.0;
  EnvironmentModel model(p, health);
  auto w = *model.step(features(1, {{{2.0, 0.0}, 0.8}})).world;
  double last_confidence = 1.0;
  for (std::int64_t k = 1; k <= 100; ++k) {
    if (k > 1) w = *model.step(features(k, {})).world;
    const double age = static_cast<double>(k - 1) * 0.02;
    if (k <= 50) {
      ASSERT_TRUE(w.ball().valid()) << k;
      EXPECT_NEAR(w.ball().confidence(), 0.8 * (1.0 - age), 1e-12);
      EXPECT_LE(w.ball().confidence(), last_confidence);
      last_confidence = w.ball().confidence();
      EXPECT_NEAR(w.ball().position().x(), 2.0, 1e-12);
    } else {
      EXPECT_FALSE(w.ball().valid()) << k;  // not seen for 1 s
      EXPECT_EQ(w.ball().confidence(), 0.0);
    }
  }
  // After the expiry a candidate far from the old track starts a new one (no gate).
  w = *model.step(features(101, {{{-3.0, 4.0}, 0.6}})).world;
  ASSERT_TRUE(w.ball().valid());
  EXPECT_NEAR(w.ball().position().x(), -3.0, 1e-12);
  EXPECT_NEAR(w.ball().position().y(), 4.0, 1e-12);
  EXPECT_EQ(counter(health, kBallGatedOut), 0U);
}

TEST(EnvironmentModel, TheBestCandidateIsChosenAndGatedOnceTheTrackExists) {
  frame::HealthStats health("environment_model");
  auto p = params();
  p.start_pose = {};
  p.ball.gate_m = 1.0;
  EnvironmentModel model(p, health);
  // No track yet: the most confident candidate wins wherever it is.
  auto w =
      *model.step(features(1, {{{1.0, 1.0}, 0.5}, {{3.0, -1.0}, 0.9}, {{0.5, 0.0}, 0.2}})).world;
  EXPECT_NEAR(w.ball().position().x(), 3.0, 1e-12);
  EXPECT_NEAR(w.ball().position().y(), -1.0, 1e-12);
  // Established: a more confident candidate 4 m away is ignored, the one near the track used.
  w = *model.step(features(2, {{{3.0, 3.0}, 0.99}, {{3.0, -0.9}, 0.4}})).world;
  EXPECT_NEAR(w.ball().position().x(), 3.0, 0.05);
  EXPECT_NEAR(w.ball().position().y(), -0.9, 0.1);
  EXPECT_DOUBLE_EQ(w.ball().confidence(), 0.4);
  // Only candidates outside the gate: no update, counted.
  const core::Vec2 before = position(w.ball());
  w = *model.step(features(3, {{{-2.0, 2.0}, 1.0}})).world;
  EXPECT_EQ(counter(health, kBallGatedOut), 1U);
  EXPECT_NEAR((position(w.ball()) - (before + velocity(w.ball()) * 0.02)).norm(), 0.0, 1e-12);
  EXPECT_LT(w.ball().confidence(), 0.4);
}

TEST(EnvironmentModel, ATrackGatedOutForSeveralFramesIsReacquired) {
  frame::HealthStats health("environment_model");
  auto p = params();
  p.start_pose = {};
  p.ball.reacquire_frames = 5;
  EnvironmentModel model(p, health);
  model.step(features(1, {{{1.0, 0.0}, 0.9}}));
  // The ball was put elsewhere: it reappears 3 m further and stays there.
  for (std::int64_t k = 2; k <= 5; ++k) {
    const auto w = *model.step(features(k, {{{4.0, 0.0}, 0.9}})).world;
    EXPECT_NEAR(w.ball().position().x(), 1.0, 1e-12) << k;  // still the old track
  }
  EXPECT_EQ(counter(health, kBallGatedOut), 4U);
  const auto w = *model.step(features(6, {{{4.0, 0.0}, 0.9}})).world;
  EXPECT_EQ(counter(health, kBallTrackRestarts), 1U);
  EXPECT_NEAR(w.ball().position().x(), 4.0, 1e-12);
  EXPECT_NEAR(velocity(w.ball()).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.ball().confidence(), 0.9);
  // A gated-in frame resets the count: four more far frames do not restart again.
  for (std::int64_t k = 7; k <= 15; ++k) {
    model.step(features(k, {{{k == 11 ? 4.0 : 7.0, 0.0}, 0.9}}));
  }
  EXPECT_EQ(counter(health, kBallTrackRestarts), 1U);
  EXPECT_EQ(counter(health, kBallGatedOut), 12U);
}

TEST(EnvironmentModel, FramesOlderThanTheOdometryHistoryAreDropped) {
  frame::HealthStats health("environment_model");
  EnvironmentModel model(params(), health);
  for (std::int64_t k = 1; k <= 100; ++k) model.step(odometry(k, {}));
  const auto old = model.step(features(20, {{{1.0, 0.0}, 0.9}}));
  EXPECT_TRUE(old.rejected.has_value());
  EXPECT_FALSE(old.world.has_value());
  EXPECT_EQ(counter(health, frame::kDroppedMessages), 1U);
  EXPECT_TRUE(model.step(features(90, {{{1.0, 0.0}, 0.9}})).world.has_value());
}

TEST(EnvironmentModel, ObstaclesAreCentredInTheWorldFrameAndCapped) {
  frame::HealthStats health("environment_model");
  auto p = params();
  p.start_pose = {1.0, 0.0, std::numbers::pi / 2};
  p.max_obstacles = 2;
  EnvironmentModel model(p, health);
  msg::VisionFeatures f = features(1, {});
  const auto add = [&f](core::Vec2 at, double width, double confidence) {
    msg::ObstacleCandidate o;
    o.position(vec(at));
    o.width(width);
    o.confidence(confidence);
    f.obstacles().push_back(o);
  };
  add({2.0, 0.0}, 0.4, 0.9);   // 2 m ahead: centre 2.2 m ahead = world (1, 2.2)
  add({0.0, -1.0}, 0.6, 0.3);  // least confident: beyond the cap
  add({0.0, 1.0}, 0.2, 0.5);   // 1 m left: centre 1.1 m left = world (-0.1, 0)
  auto w = *model.step(f).world;
  ASSERT_EQ(w.obstacles().size(), 2U);
  EXPECT_NEAR(w.obstacles()[0].position().x(), 1.0, 1e-12);
  EXPECT_NEAR(w.obstacles()[0].position().y(), 2.2, 1e-12);
  EXPECT_DOUBLE_EQ(w.obstacles()[0].radius(), 0.2);
  EXPECT_DOUBLE_EQ(w.obstacles()[0].confidence(), 0.9);
  EXPECT_NEAR(w.obstacles()[1].position().x(), -0.1, 1e-12);
  EXPECT_NEAR(w.obstacles()[1].position().y(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.obstacles()[1].radius(), 0.1);
  EXPECT_EQ(w.obstacles()[1].velocity().x(), 0.0);
  // The next frame's obstacles replace them.
  w = *model.step(features(2, {})).world;
  EXPECT_TRUE(w.obstacles().empty());
}

TEST(EnvironmentModel, RejectsBadParameters) {
  frame::HealthStats health("environment_model");
  auto p = params();
  p.robot = 0;
  EXPECT_THROW(EnvironmentModel(p, health), std::invalid_argument);
  p = params();
  p.ball.timeout_s = 0.0;
  EXPECT_THROW(EnvironmentModel(p, health), std::invalid_argument);
  p = params();
  p.ball.reacquire_frames = 0;
  EXPECT_THROW(EnvironmentModel(p, health), std::invalid_argument);
}

}  // namespace
}  // namespace omni::environment_model

// BallModel's guards: the published ball stays finite, within the walls and below the speed
// limit whatever the detections do (gaps, jumps, kicks, far candidates); a diverged filter is
// reset and counted; far detections restart the track only when they are consistent.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "environment_model/ball_model.hpp"
#include "environment_model/environment_model.hpp"

namespace omni::environment_model {
namespace {

constexpr std::int64_t kTick = 20'000'000;
constexpr int kRobot = 3;

/// A small deterministic noise source (xorshift64*), the same on every platform.
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ULL + 1U) {}
  double uniform() {
    state_ ^= state_ >> 12U;
    state_ ^= state_ << 25U;
    state_ ^= state_ >> 27U;
    return static_cast<double>((state_ * 0x2545F4914F6CDD1DULL) >> 11U) * 0x1.0p-53;
  }
  /// Approximately N(0, sigma²): the sum of four uniforms, scaled.
  double normal(double sigma) {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) sum += uniform();
    return (sum - 2.0) * std::sqrt(3.0) * sigma;
  }

 private:
  std::uint64_t state_;
};

msg::VisionFeatures features(std::int64_t k, const std::vector<WorldBallCandidate>& balls) {
  msg::VisionFeatures f;
  f.robot(static_cast<std::uint8_t>(kRobot));
  f.seq(static_cast<std::uint32_t>(k));
  f.stamp_ns(k * kTick);
  for (const WorldBallCandidate& c : balls) {
    msg::BallCandidate b;
    msg::Vec2 p;
    p.x(c.position.x());
    p.y(c.position.y());
    b.position(p);
    b.confidence(c.confidence);
    f.balls().push_back(b);
  }
  return f;
}

EnvironmentModelParams params(core::FilterKind kind) {
  EnvironmentModelParams p;
  p.team = 0;
  p.robot = kRobot;
  p.start_pose = {};  // without odometry the robot frame is the world frame
  p.ball.tracker.kind = kind;
  return p;
}

core::Vec2 position(const msg::BallEstimate& b) { return {b.position().x(), b.position().y()}; }
core::Vec2 velocity(const msg::BallEstimate& b) { return {b.velocity().x(), b.velocity().y()}; }

/// The published ball is finite, within the walls (|x| ≤ 10, |y| ≤ 7) and at most 12 m/s.
void expectSane(const msg::BallEstimate& b, std::int64_t k) {
  const core::Vec2 p = position(b);
  const core::Vec2 v = velocity(b);
  ASSERT_TRUE(p.allFinite() && v.allFinite()) << k;
  EXPECT_LE(std::abs(p.x()), 10.0) << k;
  EXPECT_LE(std::abs(p.y()), 7.0) << k;
  EXPECT_LE(v.norm(), 12.0 + 1e-9) << k;
  EXPECT_TRUE(std::isfinite(b.confidence()) && b.confidence() >= 0.0 && b.confidence() <= 1.0);
}

std::uint64_t counter(const frame::HealthStats& h, std::string_view name) {
  return h.snapshot(0).counter(name);
}

// A ball lying still, seen with 3 cm noise, hidden for 0.34 s of every 1.2 s (behind a robot):
// after each gap the thesis' H∞ filter is near its existence boundary, its gain far above 1,
// and without the guard the estimate oscillated up to millions of metres.
TEST(BallModelGuards, GapsInTheDetectionsDoNotThrowTheTrackOff) {
  for (const auto kind : {core::FilterKind::kHInfinity, core::FilterKind::kKalman}) {
    frame::HealthStats health("environment_model");
    EnvironmentModel model(params(kind), health);
    Noise noise(7);
    const core::Vec2 ball{1.0, 0.5};
    for (std::int64_t k = 1; k <= 600; ++k) {
      std::vector<WorldBallCandidate> seen;
      if (k % 60 <= 42) {
        seen.push_back({ball + core::Vec2{noise.normal(0.03), noise.normal(0.03)}, 0.9});
      }
      const msg::WorldModel w = *model.step(features(k, seen)).world;
      ASSERT_TRUE(w.ball().valid()) << k;
      expectSane(w.ball(), k);
      EXPECT_LT((position(w.ball()) - ball).norm(), 3.0) << k;
    }
    if (kind == core::FilterKind::kHInfinity) {
      EXPECT_GT(counter(health, kBallTrackResets), 0U);
    } else {
      EXPECT_EQ(counter(health, kBallTrackResets), 0U);  // the Kalman filter stays stable
    }
  }
}

// A match-like ball: kicked at up to 10 m/s in random directions, rolling out, bouncing off the
// walls, missed in 5 % of the frames, hidden for up to 0.8 s, with false positives anywhere on
// the field. Without the guard the H∞ estimate reached 10^12 m.
TEST(BallModelGuards, AKickedBouncingOccludedBallStaysSane) {
  for (const auto kind : {core::FilterKind::kHInfinity, core::FilterKind::kKalman}) {
    frame::HealthStats health("environment_model");
    EnvironmentModel model(params(kind), health);
    Noise noise(11);
    core::Vec2 ball{0.0, 0.0};
    core::Vec2 v{0.0, 0.0};
    int hidden = 0;
    double error_sum = 0.0;
    int valid = 0;
    for (std::int64_t k = 1; k <= 6000; ++k) {
      if (noise.uniform() < 0.01) {
        const double a = 6.283 * noise.uniform();
        v = 10.0 * noise.uniform() * core::Vec2{std::cos(a), std::sin(a)};
      }
      v *= 0.995;
      ball += v * 0.02;
      for (int i = 0; i < 2; ++i) {
        const double wall = i == 0 ? 10.0 : 7.0;
        if (std::abs(ball(i)) > wall) {
          ball(i) = std::copysign(wall, ball(i));
          v(i) = -0.6 * v(i);
        }
      }
      if (hidden > 0) {
        --hidden;
      } else if (noise.uniform() < 0.01) {
        hidden = 1 + static_cast<int>(40.0 * noise.uniform());
      }
      std::vector<WorldBallCandidate> seen;
      const double sigma = 0.02 + 0.04 * (1.0 + 3.0 * noise.uniform());
      if (hidden == 0 && noise.uniform() > 0.05) {
        seen.push_back({ball + core::Vec2{noise.normal(sigma), noise.normal(sigma)}, 0.8});
      }
      if (noise.uniform() < 0.02) {
        seen.push_back({{20.0 * noise.uniform() - 10.0, 14.0 * noise.uniform() - 7.0}, 0.3});
      }
      const msg::WorldModel w = *model.step(features(k, seen)).world;
      expectSane(w.ball(), k);
      if (w.ball().valid()) {
        error_sum += (position(w.ball()) - ball).norm();
        ++valid;
      }
    }
    ASSERT_GT(valid, 5000);
    EXPECT_LT(error_sum / valid, 1.0);  // a mean error, for the thesis' slow filters on kicks
  }
}

TEST(BallModelGuards, CandidatesFarOutsideTheWallsAreIgnored) {
  BallModel model({});
  // A false positive far away (or a detection put there by a wrong pose) starts no track.
  EXPECT_EQ(model.measure({{{1e200, 0.0}, 0.9}, {{0.0, 8.5}, 0.9}}, kTick),
            BallUpdate::kNoCandidate);
  EXPECT_FALSE(model.estimate(kTick).valid());
  // Within the margin beyond the walls: noise of a ball at the wall, used (and published at
  // the wall).
  EXPECT_EQ(model.measure({{{10.5, 0.0}, 0.9}}, 2 * kTick), BallUpdate::kUpdated);
  const msg::BallEstimate b = model.estimate(2 * kTick);
  ASSERT_TRUE(b.valid());
  EXPECT_DOUBLE_EQ(b.position().x(), 10.0);
}

TEST(BallModelGuards, TheExtrapolationStopsAtTheWalls) {
  BallModelParams p;
  p.tracker.kind = core::FilterKind::kKalman;
  p.timeout_s = 2.0;
  BallModel model(p);
  // Rolling along +x at 8 m/s towards the wall at x = 10, then not seen any more.
  for (std::int64_t k = 1; k <= 60; ++k) {
    model.measure({{{-2.0 + 0.16 * static_cast<double>(k), 1.0}, 0.9}}, k * kTick);
  }
  const msg::BallEstimate last = model.estimate(60 * kTick);
  ASSERT_TRUE(last.valid());
  EXPECT_GT(last.velocity().x(), 4.0);
  const msg::BallEstimate later = model.estimate(60 * kTick + 1'500'000'000);
  ASSERT_TRUE(later.valid());
  EXPECT_DOUBLE_EQ(later.position().x(), 10.0);
  EXPECT_EQ(later.velocity().x(), 0.0);  // no motion out of the field
  EXPECT_FALSE(model.estimate(60 * kTick + 2'000'000'000).valid());  // and it expires
}

TEST(BallModelGuards, InconsistentFarCandidatesNeitherRestartNorKeepTheTrackAlive) {
  frame::HealthStats health("environment_model");
  EnvironmentModel model(params(core::FilterKind::kHInfinity), health);
  ASSERT_TRUE(model.step(features(1, {{{1.0, 0.0}, 0.9}})).world->ball().valid());
  // Then only false positives, each far from the track and from the one before.
  const std::vector<core::Vec2> spots{{-6.0, 4.0}, {5.0, -5.0}, {-4.0, -6.0}, {6.0, 5.0}};
  for (std::int64_t k = 2; k <= 50; ++k) {
    const core::Vec2 at = spots[static_cast<std::size_t>(k) % spots.size()];
    const msg::WorldModel w = *model.step(features(k, {{at, 0.95}})).world;
    ASSERT_TRUE(w.ball().valid()) << k;
    EXPECT_NEAR(w.ball().position().x(), 1.0, 0.05) << k;  // the old track, not confirmed
  }
  // Not confirmed for the timeout (1 s after tick 1): invalid.
  EXPECT_FALSE(model.step(features(51, {})).world->ball().valid());
  EXPECT_EQ(counter(health, kBallTrackRestarts), 0U);
  EXPECT_EQ(counter(health, kBallGatedOut), 49U);
}

TEST(BallModelGuards, ConsistentFarDetectionsRestartTheTrackOnAllOfThem) {
  BallModelParams p;
  p.reacquire_frames = 5;
  BallModel model(p);
  for (std::int64_t k = 1; k <= 100; ++k) model.measure({{{-1.0, 0.0}, 0.9}}, k * kTick);
  // Kicked from somewhere else unseen: it appears 3 m away rolling at 5 m/s along +y.
  const auto at = [](std::int64_t k) {
    return core::Vec2{2.0, -3.0 + 0.1 * static_cast<double>(k - 101)};
  };
  for (std::int64_t k = 101; k <= 104; ++k) {
    EXPECT_EQ(model.measure({{at(k), 0.8}}, k * kTick), BallUpdate::kGatedOut);
  }
  EXPECT_EQ(model.measure({{at(105), 0.8}}, 105 * kTick), BallUpdate::kRestarted);
  const msg::BallEstimate b = model.estimate(105 * kTick);
  ASSERT_TRUE(b.valid());
  EXPECT_LT((position(b) - at(105)).norm(), 0.2);
  // The five detections were all fed to the new track: it moves their way (how fast it picks
  // the velocity up from P0 is the filter's; the thesis' P0 trusts the zero start velocity).
  EXPECT_GT(b.velocity().y(), 0.0);
  EXPECT_GT(model.estimate(106 * kTick).position().y(), b.position().y());
}

TEST(BallModelGuards, RejectsBadParameters) {
  BallModelParams p;
  p.bounds = {0.0, 7.0};
  EXPECT_THROW(BallModel{p}, std::invalid_argument);
  p = {};
  p.bounds_margin_m = -1.0;
  EXPECT_THROW(BallModel{p}, std::invalid_argument);
  p = {};
  p.max_speed = std::nan("");
  EXPECT_THROW(BallModel{p}, std::invalid_argument);
}

}  // namespace
}  // namespace omni::environment_model

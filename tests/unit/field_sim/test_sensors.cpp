// Feature-level sensors: noise statistics over many frames, range limit, misses, false
// positives, occlusion, obstacle and line features, wheel feedback.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "field_sim/field_simulation.hpp"
#include "field_sim_test_support.hpp"

namespace omni::field_sim {
namespace {

using test::quietConfig;
using test::robotAt;

struct Stats {
  double mean = 0.0;
  double sd = 0.0;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

std::vector<BallFeature> trueBalls(const RobotSensing& s) {
  std::vector<BallFeature> out;
  for (const BallFeature& b : s.balls) {
    if (b.origin == FeatureOrigin::kBall) out.push_back(b);
  }
  return out;
}

TEST(VisionNoise, BallMeanIsTruthAndSpreadGrowsWithDistance) {
  // Robot 0 sees the ball from 1 m, robot 1 from 4 m.
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.4), robotAt(0, 2, 1.0, 4.0, -1.0)});
  c.ball.initial_position = {1.0, 0.0};
  FieldSimulation sim(c);
  const int frames = 2000;
  struct Errors {
    std::vector<double> radial, bearing;
  } errors[2];
  for (int k = 0; k < frames; ++k) {
    const TickResult& r = sim.step({});
    for (int i = 0; i < 2; ++i) {
      const Vec2 truth = r.robots[i].pose.toLocal(r.ball.position);
      for (const BallFeature& b : trueBalls(r.sensing[i])) {
        errors[i].radial.push_back(b.position.norm() - truth.norm());
        errors[i].bearing.push_back(core::angleDiff(std::atan2(b.position.y(), b.position.x()),
                                                    std::atan2(truth.y(), truth.x())));
      }
    }
  }
  const double distance[2] = {1.0, 4.0};
  const DetectionNoise& n = c.sensors.ball;
  Stats radial[2];
  for (int i = 0; i < 2; ++i) {
    ASSERT_GT(errors[i].radial.size(), 1500u);
    radial[i] = stats(errors[i].radial);
    const double sigma = n.sigma_base + n.sigma_per_metre * distance[i];
    EXPECT_LT(std::abs(radial[i].mean), 5.0 * sigma / std::sqrt(errors[i].radial.size())) << i;
    EXPECT_NEAR(radial[i].sd, sigma, 0.1 * sigma) << i;
    const Stats bearing = stats(errors[i].bearing);
    EXPECT_LT(std::abs(bearing.mean), 0.002) << i;
    EXPECT_NEAR(bearing.sd, n.bearing_sigma, 0.1 * n.bearing_sigma) << i;
  }
  EXPECT_GT(radial[1].sd, 2.0 * radial[0].sd);
}

TEST(VisionNoise, RangeLimitIsRespected) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0), robotAt(1, 1, 5.4, 0.0, 0.0)});
  c.ball.initial_position = {0.0, 5.05};  // 5.05 m from robot 0, 7.4 m from robot 1
  c.sensors.ball.false_positive_rate = 2.0;
  c.sensors.obstacles.false_positive_rate = 2.0;
  FieldSimulation sim(c);
  int spurious = 0;
  for (int k = 0; k < 300; ++k) {
    const TickResult& r = sim.step({});
    for (const RobotSensing& s : r.sensing) {
      EXPECT_TRUE(trueBalls(s).empty());
      for (const BallFeature& b : s.balls) {
        EXPECT_LE(b.position.norm(), c.sensors.vision_range);
        EXPECT_GE(b.position.norm(), c.body.radius);
        ++spurious;
      }
      // The other robot's near side is 5.15 m away: out of range too.
      for (const ObstacleFeature& o : s.obstacles) {
        EXPECT_EQ(o.origin, FeatureOrigin::kFalsePositive);
        EXPECT_LE(o.position.norm(), c.sensors.vision_range);
      }
    }
  }
  EXPECT_GT(spurious, 0);
  // Just inside the range it is seen.
  sim.placeBall({0.0, 4.9});
  int seen = 0;
  for (int k = 0; k < 50; ++k) seen += static_cast<int>(trueBalls(sim.step({}).sensing[0]).size());
  EXPECT_GT(seen, 40);
}

TEST(VisionNoise, MissAndFalsePositiveRatesMatchTheConfig) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
  c.ball.initial_position = {2.0, 0.5};
  c.sensors.ball.miss_probability = 0.25;
  c.sensors.ball.false_positive_rate = 0.5;
  FieldSimulation sim(c);
  const int frames = 2000;
  int detected = 0;
  int spurious = 0;
  for (int k = 0; k < frames; ++k) {
    const RobotSensing& s = sim.step({}).sensing[0];
    detected += static_cast<int>(trueBalls(s).size());
    spurious += static_cast<int>(s.balls.size() - trueBalls(s).size());
  }
  // 3.5 standard errors of a binomial (0.0097) and a Poisson mean (0.016).
  EXPECT_NEAR(static_cast<double>(detected) / frames, 0.75, 0.034);
  EXPECT_NEAR(static_cast<double>(spurious) / frames, 0.5, 0.056);
}

TEST(VisionNoise, OcclusionHidesTheBallBehindAnObstacle) {
  for (bool occlusion : {true, false}) {
    FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0)});
    c.ball.initial_position = {3.0, 0.0};
    c.sensors.occlusion = occlusion;
    ObstacleConfig o;
    o.position = {1.5, 0.0};
    c.obstacles.push_back(o);
    FieldSimulation sim(c);
    int seen = 0;
    for (int k = 0; k < 100; ++k) seen += static_cast<int>(trueBalls(sim.step({}).sensing[0]).size());
    if (occlusion) {
      EXPECT_EQ(seen, 0);
    } else {
      EXPECT_GT(seen, 85);
    }
  }
}

TEST(VisionNoise, ObstaclesAreReportedAtTheirNearestPointWithTheirWidth) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 0.0, 0.0, 0.0), robotAt(1, 2, 3.0, 0.0, 2.0)});
  ObstacleConfig o;
  o.position = {0.0, -2.0};
  o.radius = 0.4;
  c.obstacles.push_back(o);
  c.sensors.obstacles.false_positive_rate = 0.0;
  FieldSimulation sim(c);
  std::vector<double> robot_x, robot_y, robot_w, box_y, box_w;
  for (int k = 0; k < 1000; ++k) {
    for (const ObstacleFeature& f : sim.step({}).sensing[0].obstacles) {
      if (f.origin == FeatureOrigin::kRobot) {
        EXPECT_EQ(f.source, 1);
        robot_x.push_back(f.position.x());
        robot_y.push_back(f.position.y());
        robot_w.push_back(f.width);
      } else {
        EXPECT_EQ(f.origin, FeatureOrigin::kObstacle);
        EXPECT_EQ(f.source, 0);
        box_y.push_back(f.position.y());
        box_w.push_back(f.width);
      }
    }
  }
  ASSERT_GT(robot_x.size(), 900u);
  ASSERT_GT(box_y.size(), 900u);
  EXPECT_NEAR(stats(robot_x).mean, 3.0 - c.body.radius, 0.01);
  EXPECT_NEAR(stats(robot_y).mean, 0.0, 0.01);
  EXPECT_NEAR(stats(robot_w).mean, 2 * c.body.radius, 0.01);
  EXPECT_NEAR(stats(box_y).mean, -(2.0 - 0.4), 0.01);
  EXPECT_NEAR(stats(box_w).mean, 0.8, 0.01);
}

double distanceToLines(const FieldLayout& layout, const Vec2& p) {
  double best = 1e9;
  for (const Segment& s : layout.lineSegments()) {
    best = std::min(best, (closestPointOnSegment(s, p) - p).norm());
  }
  for (const Circle& c : layout.lineCircles()) {
    best = std::min(best, std::abs((p - c.centre).norm() - c.radius));
  }
  return best;
}

TEST(VisionNoise, LinePointsLieOnTheFieldLines) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, 1.2, 0.8, 0.3)});
  FieldSimulation sim(c);
  const DetectionNoise& n = c.sensors.lines;
  int points = 0;
  double worst_normalized = 0.0;
  for (int k = 0; k < 200; ++k) {
    const TickResult& r = sim.step({});
    for (const LinePointFeature& f : r.sensing[0].line_points) {
      ASSERT_EQ(f.origin, FeatureOrigin::kFieldLine);
      const double d = f.position.norm();
      const double sigma = n.sigma_base + n.sigma_per_metre * d + d * n.bearing_sigma;
      const Vec2 world = r.robots[0].pose.toParent(f.position);
      worst_normalized = std::max(worst_normalized, distanceToLines(sim.layout(), world) / sigma);
      EXPECT_LE(d, c.sensors.vision_range + 5 * sigma);
      ++points;
    }
  }
  // Near the centre spot a 5 m scan crosses the halfway line and the centre circle: a few
  // points per frame.
  EXPECT_GT(points, 200 * 3);
  EXPECT_LT(worst_normalized, 5.0);
}

TEST(WheelFeedback, EncodersCountTheTravelledDistance) {
  FieldSimConfig c = quietConfig({robotAt(0, 1, -2.0, 0.0, 0.0)});
  FieldSimulation sim(c);
  std::int64_t sum[3] = {0, 0, 0};
  std::vector<double> speed_error;
  for (int k = 0; k < 100; ++k) {
    const TickResult& r = sim.step({test::drive({0, 1}, sim.tick(), 1.0, 0.0, 0.0)});
    const WheelFeedback& w = r.sensing[0].wheels;
    for (int i = 0; i < 3; ++i) {
      sum[i] += w.encoder_increments[static_cast<std::size_t>(i)];
      EXPECT_EQ(sum[i], w.encoder_counts[static_cast<std::size_t>(i)]);
      speed_error.push_back(w.speeds(i) - r.robots[0].wheel_actual(i));
    }
  }
  // Straight ahead along x_m: wheel 1 rolls along 30°, wheel 2 along 150°, wheel 3 across.
  const double travelled = sim.latest().robots[0].pose.x + 2.0;
  const double cpm = c.sensors.encoder_counts_per_metre;
  const double c30 = std::cos(std::numbers::pi / 6);
  EXPECT_NEAR(sum[0] / cpm, c30 * travelled, 1e-3);
  EXPECT_NEAR(sum[1] / cpm, -c30 * travelled, 1e-3);
  EXPECT_NEAR(sum[2] / cpm, 0.0, 1e-4);
  const Stats s = stats(speed_error);
  EXPECT_LT(std::abs(s.mean), 0.002);
  EXPECT_NEAR(s.sd, c.sensors.wheel_speed_sigma, 0.15 * c.sensors.wheel_speed_sigma);
}

}  // namespace
}  // namespace omni::field_sim

#include "field_sim/vision_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace omni::field_sim {
namespace {

constexpr double kPi = std::numbers::pi;

double sigmaAt(const DetectionNoise& n, double range) {
  return n.sigma_base + n.sigma_per_metre * range;
}

}  // namespace

VisionSensor::VisionSensor(const SensorConfig& config, double body_radius)
    : config_(config), body_radius_(body_radius) {}

bool VisionSensor::occluded(const Vec2& from, const Vec2& to, int self, int target,
                            const VisionScene& scene) const {
  if (!config_.occlusion) return false;
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
    if (i == self || i == target) continue;
    const VisibleBody& b = scene.bodies[static_cast<std::size_t>(i)];
    if (segmentHitsCircle(from, to, b.centre, b.radius)) return true;
  }
  return false;
}

Vec2 VisionSensor::noisyPoint(double range, double bearing, const DetectionNoise& n,
                              NoiseStream& noise) const {
  const double r = range + noise.normal(sigmaAt(n, range));
  const double phi = bearing + noise.normal(n.bearing_sigma);
  return {r * std::cos(phi), r * std::sin(phi)};
}

double VisionSensor::confidence(double range) const {
  return std::clamp(1.0 - 0.5 * range / config_.vision_range, 0.05, 1.0);
}

Vec2 VisionSensor::falsePositivePosition(NoiseStream& noise) const {
  // Uniform over the annulus: r² uniform between the inner and outer radius squared.
  const double inner = std::min(body_radius_, config_.vision_range);
  const double outer = config_.vision_range;
  const double r = std::sqrt(noise.uniform(inner * inner, outer * outer));
  const double phi = noise.uniform(-kPi, kPi);
  return {r * std::cos(phi), r * std::sin(phi)};
}

void VisionSensor::sense(const Pose2& pose, int self, const VisionScene& scene,
                         const FieldLayout& layout, NoiseStream& noise, RobotSensing& out) const {
  const Vec2 eye = pose.position();
  const double range_limit = config_.vision_range;

  // Ball.
  {
    const Vec2 local = pose.toLocal(scene.ball);
    const double d = local.norm();
    if (d <= range_limit && !occluded(eye, scene.ball, self, -1, scene) &&
        !noise.bernoulli(config_.ball.miss_probability)) {
      out.balls.push_back({noisyPoint(d, std::atan2(local.y(), local.x()), config_.ball, noise),
                           confidence(d), FeatureOrigin::kBall});
    }
    const int spurious = noise.poisson(config_.ball.false_positive_rate);
    for (int k = 0; k < spurious; ++k) {
      const Vec2 p = falsePositivePosition(noise);
      out.balls.push_back({p, noise.uniform(0.05, 0.5), FeatureOrigin::kFalsePositive});
    }
  }

  // Obstacles: every other body.
  for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
    if (i == self) continue;
    const VisibleBody& b = scene.bodies[static_cast<std::size_t>(i)];
    const Vec2 to_centre = b.centre - eye;
    const double centre_distance = to_centre.norm();
    if (centre_distance <= b.radius) continue;  // inside it: nothing sensible to report
    const Vec2 nearest = b.centre - b.radius * to_centre / centre_distance;
    const double d = centre_distance - b.radius;
    if (d > range_limit || occluded(eye, nearest, self, i, scene)) continue;
    if (noise.bernoulli(config_.obstacles.miss_probability)) continue;
    const Vec2 local = pose.toLocal(nearest);
    const Vec2 p = noisyPoint(d, std::atan2(local.y(), local.x()), config_.obstacles, noise);
    const double width =
        std::max(0.0, 2.0 * b.radius + noise.normal(sigmaAt(config_.obstacles, d)));
    out.obstacles.push_back({p, width, confidence(d), b.origin, b.index});
  }
  {
    const int spurious = noise.poisson(config_.obstacles.false_positive_rate);
    for (int k = 0; k < spurious; ++k) {
      const Vec2 p = falsePositivePosition(noise);
      const double width = noise.uniform(0.1, 0.6);
      out.obstacles.push_back({p, width, noise.uniform(0.05, 0.5), FeatureOrigin::kFalsePositive});
    }
  }

  // Line points along radial scan lines.
  if (config_.line_points) {
    const int rays = config_.line_scan_rays;
    for (int j = 0; j < rays; ++j) {
      const double bearing = 2.0 * kPi * j / rays;
      const Vec2 dir = core::unitVector(pose.theta + bearing);
      double reach = range_limit;
      if (config_.occlusion) {
        for (int i = 0; i < static_cast<int>(scene.bodies.size()); ++i) {
          if (i == self) continue;
          const VisibleBody& b = scene.bodies[static_cast<std::size_t>(i)];
          const double t = rayCircleEntry(eye, dir, b.centre, b.radius);
          if (t >= 0.0) reach = std::min(reach, t);
        }
      }
      for (double t : layout.lineCrossings(eye, dir, body_radius_, reach)) {
        if (noise.bernoulli(config_.lines.miss_probability)) continue;
        out.line_points.push_back(
            {noisyPoint(t, bearing, config_.lines, noise), confidence(t), FeatureOrigin::kFieldLine});
      }
    }
    const int spurious = noise.poisson(config_.lines.false_positive_rate);
    for (int k = 0; k < spurious; ++k) {
      const Vec2 p = falsePositivePosition(noise);
      out.line_points.push_back({p, noise.uniform(0.05, 0.5), FeatureOrigin::kFalsePositive});
    }
  }
}

}  // namespace omni::field_sim

#pragma once
// Feature-level camera model: what the image processor would report, without rendering.
//
// Noise model (SensorConfig documents the defaults): a feature at true distance d and bearing
// φ (robot frame) is reported at range d + N(0, σ(d)²), σ(d) = a + b·d, and bearing
// φ + N(0, σ_φ²), converted to x, y. Features beyond vision_range are never reported; each
// one in range is missed with miss_probability; with occlusion on, a feature whose line of
// sight from the robot centre passes through another robot or obstacle is not seen. False
// positives arrive as a Poisson number per frame, uniform over the visible annulus between
// the robot's body and vision_range. Confidence: 1 − d/(2·range) for real features (closer
// is surer), uniform in [0.05, 0.5] for false ones.
// Obstacles (other robots and obstacles) are reported at their point nearest the observer,
// with apparent width 2r + N(0, σ(d)²). Line points come from radial scan lines, as a real
// line detector scans the omnidirectional image: every crossing of a scan line with a field
// line between the body's edge and vision_range is a candidate.

#include <vector>

#include "field_sim/field_config.hpp"
#include "field_sim/field_layout.hpp"
#include "field_sim/noise.hpp"
#include "field_sim/sensor_output.hpp"

namespace omni::field_sim {

/// A body the camera sees and that can hide what is behind it.
struct VisibleBody {
  Vec2 centre;
  double radius;
  FeatureOrigin origin;  ///< kRobot or kObstacle
  int index;             ///< index in the truth's robots or obstacles
};

/// What is on the field at the frame's instant.
struct VisionScene {
  Vec2 ball;
  std::vector<VisibleBody> bodies;  ///< every robot (the observer included) and obstacle
};

/// One robot's camera, stateless; the caller owns the robot's noise stream.
class VisionSensor {
 public:
  /// config taken as validated; body_radius: the observer's own body hides what is under it.
  VisionSensor(const SensorConfig& config, double body_radius);

  /// Fills out.balls, out.obstacles and out.line_points for an observer at `pose` that is
  /// scene.bodies[self] (excluded from what it sees).
  void sense(const Pose2& pose, int self, const VisionScene& scene, const FieldLayout& layout,
             NoiseStream& noise, RobotSensing& out) const;

 private:
  bool occluded(const Vec2& from, const Vec2& to, int self, int target,
                const VisionScene& scene) const;
  Vec2 noisyPoint(double range, double bearing, const DetectionNoise& n, NoiseStream& noise) const;
  double confidence(double range) const;
  Vec2 falsePositivePosition(NoiseStream& noise) const;

  SensorConfig config_;
  double body_radius_;
};

}  // namespace omni::field_sim

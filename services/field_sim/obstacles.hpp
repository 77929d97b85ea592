#pragma once
// Obstacles as kinematic bodies: their motion is a closed-form function of simulated time, so
// nothing pushes them and a run's obstacle positions never depend on the step size.

#include "field_sim/field_config.hpp"

namespace omni::field_sim {

/// A circular obstacle on its configured track.
class MovingObstacle {
 public:
  /// The config is taken as validated (validate()).
  explicit MovingObstacle(const ObstacleConfig& config);

  /// Centre at simulated time t ≥ 0 [s]. kLinear runs a triangle wave between position and
  /// end (at position when t = 0); kCircular starts at angle `phase` on its circle.
  Vec2 position(double t) const;
  /// Velocity at time t (the derivative of position(t); at a linear track's turning points,
  /// the velocity of the leg that starts there).
  Vec2 velocity(double t) const;
  double radius() const { return config_.radius; }
  const ObstacleConfig& config() const { return config_; }

 private:
  ObstacleConfig config_;
};

}  // namespace omni::field_sim

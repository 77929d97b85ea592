#pragma once
// Simulated wheel encoders and speed feedback of one robot.

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "field_sim/noise.hpp"
#include "field_sim/sensor_output.hpp"

namespace omni::field_sim {

/// Integer encoder counts from the wheels' travel (the fraction below one count carried to
/// the next tick, so counts never drift from the travelled distance), and the actual wheel
/// speeds with Gaussian noise.
class WheelEncoders {
 public:
  /// counts_per_metre > 0 and speed_sigma ≥ 0 (taken as validated).
  WheelEncoders(double counts_per_metre, double speed_sigma);

  /// Feedback for a tick in which the wheels travelled `travel` [m] and end at `speeds`.
  WheelFeedback update(const Eigen::Vector3d& travel, const Eigen::Vector3d& speeds,
                       NoiseStream& noise);

 private:
  double counts_per_metre_;
  double speed_sigma_;
  Eigen::Vector3d remainder_ = Eigen::Vector3d::Zero();  // fractional counts not yet reported
  std::array<std::int64_t, 3> counts_{0, 0, 0};
};

}  // namespace omni::field_sim

#pragma once
// The ball's motion model for tracking, one Cartesian axis at a time (thesis ch. 6.4):
// state x = [p; ṗ], constant velocity between samples, the unknown acceleration (friction,
// pushes of the robot) treated as process noise w entering through [T²/2; T] (6.9), and the
// position measured by the vision system (6.10). The two axes are decoupled, so the thesis
// runs one filter per axis (ch. 6.5); so does BallTracker.

#include <Eigen/Core>

namespace omni::core {

/// Per-axis state [position; velocity] and its 2×2 matrices.
using AxisVector = Eigen::Vector2d;
using AxisMatrix = Eigen::Matrix2d;
using AxisRow = Eigen::RowVector2d;

/// Nominal sampling interval T [s]: the camera delivers up to 50 images per second (ch. 6.5).
inline constexpr double kBallTrackingNominalDt = 0.02;

namespace constant_velocity {

/// (6.9) state transition A(T) = [1 T; 0 1].
inline AxisMatrix transition(double dt) {
  AxisMatrix a;
  a << 1.0, dt, 0.0, 1.0;
  return a;
}

/// (6.9) noise input B(T) = [T²/2; T]: the state change caused by an acceleration held for T.
inline AxisVector noiseInput(double dt) { return {0.5 * dt * dt, dt}; }

/// (6.10) measurement row C = [1 0]: only the position is observed.
inline AxisRow measurement() { return {1.0, 0.0}; }

/// B σ² Bᵀ: the covariance of the state change caused by a white acceleration of variance σ²
/// (the Kalman filter's Q for model (6.9)); with σ² = W it is the H∞ filter's B W Bᵀ.
inline AxisMatrix processCovariance(double dt, double accel_variance) {
  const AxisVector b = noiseInput(dt);
  return accel_variance * b * b.transpose();
}

}  // namespace constant_velocity
}  // namespace omni::core

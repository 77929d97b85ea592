#pragma once
// Identified actuator dynamics (thesis ch. 3.5.1, (3.19–3.21)) and wheel saturation.
//
// The thesis identifies one model per robot-frame velocity component (ẋ_m, ẏ_m, ω), not per
// wheel: the commands were robot velocities and the three channels are decoupled through the
// full-rank kinematics. ActuatorModel therefore maps commanded wheel speeds to robot-frame
// velocity (forward kinematics), runs the three identified channels, and maps back. The frame
// is ERRATA's (X_m along the heading).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/kinematics/three_wheel.hpp"

namespace omni::core {

/// A continuous-time SISO transfer function num(s)/den(s); coefficients in descending powers
/// of s. The constructor requires a proper function (deg num ≤ deg den), a non-zero leading
/// denominator coefficient and finite coefficients.
struct TransferFunction {
  std::vector<double> numerator;
  std::vector<double> denominator;

  TransferFunction(std::vector<double> num, std::vector<double> den);
  /// num(0)/den(0); throws std::domain_error when den(0) = 0 (a pole at s = 0).
  double dcGain() const;
};

/// (3.19) ẋ_m,c → ẋ_m: 8.7948(s + 58.47) / ((s + 73.66)(s + 6.897)); DC gain ≈ 1.012.
TransferFunction actuatorTransferX();
/// (3.20) ẏ_m,c → ẏ_m: 2.4525(s + 48.83)(s + 6.185) / ((s + 28.45)(s² + 6.837s + 25.97));
/// DC gain ≈ 1.003.
TransferFunction actuatorTransferY();
/// (3.21) ω_c → ω: 1.667(s + 45.37) / (s² + 6.759s + 76.11); DC gain ≈ 0.994.
TransferFunction actuatorTransferOmega();

/// A SISO transfer function discretized exactly with a zero-order hold at step dt:
/// x⁺ = A_d x + B_d u, y = C x + D u, with [A_d B_d; 0 1] = exp([A B; 0 0]·dt) of the
/// controllable canonical realization (A, B, C, D). Exact for inputs held constant over each
/// step, so models at 20 ms and 1 ms agree at common sample instants.
class DiscreteSisoSystem {
 public:
  /// Throws std::invalid_argument unless 0 < dt ≤ 1 s (an upper bound catching milliseconds).
  DiscreteSisoSystem(const TransferFunction& tf, double dt);

  /// Holds input u over one step and returns the output at the end of it.
  double step(double u);
  /// Output at the current instant with the last input still held.
  double output() const { return output_; }
  /// Back to rest (zero state, zero output).
  void reset();

  double dt() const { return dt_; }
  const Eigen::MatrixXd& stateMatrix() const { return ad_; }
  const Eigen::VectorXd& inputMatrix() const { return bd_; }
  const Eigen::RowVectorXd& outputMatrix() const { return c_; }
  double feedthrough() const { return d_; }

 private:
  double dt_;
  Eigen::MatrixXd ad_;
  Eigen::VectorXd bd_;
  Eigen::RowVectorXd c_;
  double d_;
  Eigen::VectorXd x_;
  double output_ = 0.0;
};

/// The robot's identified actuators (3.19–3.21) at a configurable step (20 ms for the
/// controllers, e.g. 1 ms in the simulator). Maps commanded to actual velocities; starts at
/// rest. Non-finite command components are taken as 0 so the state can never be poisoned.
/// It does not saturate: clip commands with saturateWheels() first (Fig. 3.10 order).
class ActuatorModel {
 public:
  /// Throws std::invalid_argument unless 0 < dt ≤ 1 s.
  ActuatorModel(const RobotGeometry& geometry, double dt);

  /// Applies commanded wheel speeds (q̇1, q̇2, q̇3) for one step; returns the actual ones.
  Eigen::Vector3d step(const Eigen::Vector3d& commanded_wheel_speeds);
  /// Applies a commanded robot-frame velocity (ẋ_m, ẏ_m, ω) for one step; returns the actual.
  Eigen::Vector3d stepRobot(const Eigen::Vector3d& commanded_robot_velocity);

  /// Actual robot-frame velocity (ẋ_m, ẏ_m, ω) now.
  Eigen::Vector3d robotVelocity() const;
  /// Actual wheel speeds now.
  Eigen::Vector3d wheelSpeeds() const;
  /// Back to rest.
  void reset();

  double dt() const { return dt_; }
  const RobotGeometry& geometry() const { return geometry_; }

 private:
  RobotGeometry geometry_;
  double dt_;
  std::array<DiscreteSisoSystem, 3> channels_;  // ẋ_m, ẏ_m, ω
};

/// Wheel saturation: each wheel speed clipped to [−q̇_m, q̇_m]. NaN becomes 0 (a NaN must never
/// reach a motor); ±∞ becomes ±q̇_m. Throws std::invalid_argument unless q̇_m is positive and
/// finite.
Eigen::Vector3d saturateWheels(const Eigen::Vector3d& wheel_speeds, double max_wheel_speed);

/// True iff every wheel speed is finite and |q̇_i| ≤ q̇_m + tolerance.
bool wheelsWithinLimit(const Eigen::Vector3d& wheel_speeds, double max_wheel_speed,
                       double tolerance = 0.0);

}  // namespace omni::core

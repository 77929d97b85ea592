#pragma once
// The trajectory the NMPC predicts for one sequence of inputs: what the tests and the
// diagnostics look at.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Predicted trajectory over the horizon for one input sequence. Index j is time k + jτ.
struct NmpcPrediction {
  std::vector<Pose2> poses;                   ///< robot pose, j = 0..N (θ not wrapped)
  std::vector<Eigen::Vector3d> errors;        ///< x_e: (y_e, θ_e, 0) or (x_e, y_e, θ_e), j = 0..N
  std::vector<double> reference_s;            ///< arc length of Q or of the virtual vehicle, 0..N
  std::vector<Eigen::Vector3d> commands;      ///< robot-frame (ẋ_m, ẏ_m, ω) over step j, 0..N−1
  std::vector<Eigen::Vector3d> wheel_speeds;  ///< q̇ of commands[j] (5.53c), j = 0..N−1
  std::vector<double> s_dot;                  ///< reference rate ṡ over step j, 0..N−1
  Eigen::Vector3d terminal_command = Eigen::Vector3d::Zero();  ///< terminal controller's
  Eigen::Vector3d terminal_wheel_speeds = Eigen::Vector3d::Zero();  ///< its q̇ (5.32)/(5.45)
  double terminal_sin_alpha = 0.0;  ///< u_lat^L / v_R of (5.31)/(5.44)
  double objective = 0.0;           ///< J of (5.52)
};

}  // namespace omni::core

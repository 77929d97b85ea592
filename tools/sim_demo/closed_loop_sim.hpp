#pragma once
// A closed loop without middleware: one robot with the kinematic model (3.2), the identified
// actuator dynamics (3.19–3.21) and the wheel limit, driven every control cycle by the ch. 4
// path follower. The plant runs at a finer step than the controller, like the real robot
// whose motors keep moving between two 20 ms commands.

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "core/control/path_follower.hpp"
#include "core/kinematics/actuator.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "core/paths/path.hpp"
#include "eval/path_metrics.hpp"

namespace omni::tools {

struct ClosedLoopConfig {
  double control_period = 0.02;  ///< [s] controller cycle (the thesis' 20 ms)
  int plant_substeps = 20;       ///< plant steps per control cycle (1 ms at 20 ms)
  core::Pose2 start{};           ///< initial pose; the robot starts at rest
  core::PathFollowerParams follower{};
};

/// What one control cycle did, from the simulator's ground truth.
struct CycleRecord {
  double time = 0.0;
  core::Pose2 pose{};
  double distance_error = 0.0;     ///< signed distance to the path (ground-truth projection)
  double orientation_error = 0.0;  ///< wrap(θ_d − θ)
  Eigen::Vector3d commanded_wheels = Eigen::Vector3d::Zero();
  Eigen::Vector3d actual_wheels = Eigen::Vector3d::Zero();
  bool saturated = false;  ///< the wheel limit changed the controller's wish this cycle
  double s_dot = 0.0;
};

class ClosedLoopSim {
 public:
  ClosedLoopSim(std::shared_ptr<const core::Path> path, const core::RobotGeometry& geometry,
                const ClosedLoopConfig& config);

  /// One control cycle: measure, control, then run the plant for one period.
  CycleRecord step();

  double time() const { return time_; }
  const eval::PathMetrics& metrics() const { return metrics_; }

 private:
  std::shared_ptr<const core::Path> path_;
  core::RobotGeometry geometry_;
  ClosedLoopConfig config_;
  core::PathFollower follower_;
  core::ActuatorModel actuator_;
  core::Pose2 pose_;
  Eigen::Vector3d velocity_robot_ = Eigen::Vector3d::Zero();  // actual (ẋ_m, ẏ_m, ω)
  std::optional<double> truth_hint_;
  long cycle_ = 0;
  double time_ = 0.0;
  eval::PathMetrics metrics_;
};

}  // namespace omni::tools

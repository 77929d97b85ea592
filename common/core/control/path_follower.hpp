#pragma once
// The complete motion controller of ch. 4 for one robot: a path-following translation
// controller (orthogonal projection or Virtual Vehicle), a desired-orientation law, the
// rotation PD, and the kinematics that turn the world-frame inputs of the linearized system
// (3.5) into a robot-frame command the wheels can realise (fig. 3.4, 3.10, 3.11).
//
// Per cycle: (u1, u2) from the translation controller → robot frame through the inverse of
// (3.2) at the measured θ → the rotation bounds [l_b, u_b] this translation leaves (translation
// priority, ch. 3.5.2) → ω from the PD saturated into them (4.25–4.26) → the kinematics
// module's allocation, which keeps every wheel within q̇_m (and, only if v_d alone is
// infeasible in the current direction, shortens the translation).

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "core/control/desired_orientation.hpp"
#include "core/control/orthogonal_projection.hpp"
#include "core/control/rotation_pd.hpp"
#include "core/control/virtual_vehicle.hpp"
#include "core/geometry/pose2.hpp"
#include "core/kinematics/saturation.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "core/paths/path.hpp"

namespace omni::core {

/// Which formulation of the path-following problem steers the translation (ch. 4.2).
enum class TranslationMethod { kOrthogonalProjection, kVirtualVehicle };

/// Which desired orientation the rotation PD tracks (the two ch. 4.4 experiments).
enum class OrientationMode {
  kConstant,   ///< θ_d = constant_orientation
  kCurvature,  ///< θ_d = θ_P + a·c·v_d² (4.29) at the translation controller's reference point
};

/// Everything the follower is configured with; each part is validated by its own class, the
/// parameters of the translation method not selected are ignored. v_d is the selected
/// translation controller's desired_speed; translation priority assumes v_d ≤ q̇_m (ch. 3.5.2),
/// above that the allocation shortens the translation where a direction needs it.
struct PathFollowerParams {
  TranslationMethod method = TranslationMethod::kOrthogonalProjection;
  OrthogonalProjectionParams orthogonal_projection{};
  VirtualVehicleParams virtual_vehicle{};
  RotationPdParams rotation{};
  OrientationMode orientation = OrientationMode::kConstant;
  double constant_orientation = 0.0;  ///< [rad], used with OrientationMode::kConstant
  CurvatureOrientationParams curvature_orientation{};
};

/// One cycle's command and what led to it.
struct PathFollowerOutput {
  /// Robot-frame (ẋ_m, ẏ_m, ω) whose wheel speeds are within ±q̇_m.
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  Vec2 world_translation = Vec2::Zero();  ///< (u1, u2) of (3.5) before the allocation
  double s = 0.0;              ///< reference point: Q (orth. projection) or the virtual vehicle
  double s_dot = 0.0;          ///< its rate along the path
  double lateral_error = 0.0;  ///< x_n or y_e, positive left of the path [m]
  double along_error = 0.0;    ///< x_e (Virtual Vehicle); 0 for orthogonal projection [m]
  double lyapunov = 0.0;       ///< the active translation controller's V
  OrientationReference orientation_reference;
  RotationPdOutput rotation;
  OmegaBounds omega_bounds{0.0, 0.0};  ///< [l_b, u_b] left by the translation
  bool translation_reduced = false;    ///< v_d alone would have saturated a wheel
};

/// Combines translation controller, orientation law, rotation PD and kinematics; owns the
/// projection hint or the virtual vehicle, so it is one object per robot and path.
class PathFollower {
 public:
  /// Throws std::invalid_argument for a null path or invalid parameters of a part in use.
  PathFollower(std::shared_ptr<const Path> path, const Pose2& start, const RobotGeometry& geometry,
               const PathFollowerParams& params = {});

  /// Follows a new path from `start` (a fresh projection, the virtual vehicle at it).
  void reset(std::shared_ptr<const Path> path, const Pose2& start);

  /// One control cycle for the measured pose and rotation rate; dt [s] advances the virtual
  /// vehicle (ignored by the orthogonal projection). Throws std::invalid_argument unless dt is
  /// finite and ≥ 0.
  PathFollowerOutput step(const Pose2& pose, double measured_omega, double dt);

  const PathFollowerParams& params() const { return params_; }
  const Path& path() const { return *path_; }

 private:
  std::shared_ptr<const Path> path_;
  RobotGeometry geometry_;
  PathFollowerParams params_;
  OrthogonalProjectionController projection_;
  RotationPd rotation_;
  CurvatureOrientation curvature_law_;
  std::optional<VirtualVehicleController> virtual_vehicle_;
  std::optional<double> hint_;
};

}  // namespace omni::core

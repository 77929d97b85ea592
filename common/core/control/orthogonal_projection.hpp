#pragma once
// Orthogonal-projection path following for an omnidirectional robot (thesis ch. 4.2.2).
//
// The reference point Q is the orthogonal projection of the robot position R on the path. The
// robot is steered along an exponential curve onto the tangent at Q: the angle between its
// translation direction and the tangent is α_e = arctan(−k·x_n) (4.11). Because an omni robot
// translates in any direction, α = α_e + θ_P is commanded directly as the world-frame input
// (u1, u2) of the linearized system (3.5). With ẋ_n = v_d sin α_e (4.5) the distance decays
// monotonically wherever the projection is smooth, i.e. inside the tube 1 − c·x_n > 0.

#include <optional>

#include "core/geometry/pose2.hpp"
#include "core/paths/path.hpp"

namespace omni::core {

/// Parameters of the orthogonal-projection controller. k_d and k_θ only weight the Lyapunov
/// function reported for diagnostics; they do not change the command.
struct OrthogonalProjectionParams {
  double gain = 2.5;             ///< k [1/m] of (4.11); ch. 4.4 uses k = 2.5
  double desired_speed = 1.0;    ///< v_d [m/s] ≥ 0; ch. 4.4 uses 1 m/s
  double lyapunov_kd = 1.0;      ///< k_d > 0 of V in (4.14)
  double lyapunov_ktheta = 1.0;  ///< k_θ > 0 of V in (4.14)
};

/// One evaluation of the orthogonal-projection controller: the command and its diagnostics.
struct OrthogonalProjectionOutput {
  double u1 = 0.0;                ///< world-frame ẋ input of (3.5) [m/s]
  double u2 = 0.0;                ///< world-frame ẏ input of (3.5) [m/s]
  double s = 0.0;                 ///< arc length of Q; pass it back as the next call's hint
  double x_n = 0.0;               ///< signed distance R − Q, positive left of the tangent [m]
  double alpha_e = 0.0;           ///< α_e = arctan(−k x_n) [rad]
  double alpha = 0.0;             ///< commanded world direction α = α_e + θ_P, wrapped [rad]
  double theta_p = 0.0;           ///< path tangent θ_P at Q [rad]
  double curvature = 0.0;         ///< c at Q [1/m]
  double s_dot = 0.0;             ///< rate of Q along the path, (4.4) [m/s]
  double lyapunov = 0.0;          ///< V = ½k_d x_n² + ½k_θ α_e² of (4.14)
  bool near_singularity = false;  ///< 1 − c·x_n < kMinProjectionDenominator: ṡ was limited

  Vec2 u() const { return {u1, u2}; }
};

/// Below this value of 1 − c·x_n the robot is at (or beyond) the centre of curvature, where
/// the projection jumps and (4.4) is singular; ṡ is then computed with this value instead.
inline constexpr double kMinProjectionDenominator = 0.05;

/// The orthogonal-projection path-following law (4.11) with the world-frame inputs (3.22–3.23).
/// Stateless: the caller keeps the previous s and passes it as the projection hint, which keeps
/// Q on the current branch where the path comes close to itself (e.g. the crossing of an eight).
class OrthogonalProjectionController {
 public:
  /// Throws std::invalid_argument unless gain > 0, desired_speed ≥ 0 and the Lyapunov weights
  /// are > 0, all finite.
  explicit OrthogonalProjectionController(const OrthogonalProjectionParams& params = {});

  /// Command for a robot at world position `position` following `path`.
  OrthogonalProjectionOutput compute(const Vec2& position, const Path& path,
                                     std::optional<double> hint = std::nullopt) const;

  const OrthogonalProjectionParams& params() const { return params_; }

 private:
  OrthogonalProjectionParams params_;
};

/// Rate of the projection Q along the path for a robot moving at speed v_R with angle error
/// α_e at signed distance x_n from a path of curvature c: ṡ = v_R cos α_e / (1 − c x_n); (4.4).
/// The denominator is floored at kMinProjectionDenominator (see there).
double projectionRate(double speed, double alpha_e, double curvature, double x_n);

/// Lyapunov candidate of the orthogonal-projection loop: V = ½k_d x_n² + ½k_θ α_e²; (4.14).
double orthogonalProjectionLyapunov(double kd, double ktheta, double x_n, double alpha_e);

}  // namespace omni::core

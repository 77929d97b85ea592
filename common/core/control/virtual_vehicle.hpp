#pragma once
// Virtual-Vehicle path following for an omnidirectional robot (thesis ch. 4.2, the subsection
// after 4.2.2, whose heading and error model (4.16–4.17) were lost in the text).
//
// The reference point is a virtual vehicle at arc length s whose speed ṡ is a control input.
// The robot's position relative to it, in the path frame at s, is (x_e, y_e) (x_e along the
// tangent, y_e positive left). The error kinematics, lost in the text and restored in ERRATA, are
//   ẋ_e = (c(s)·y_e − 1)·ṡ + v_R cos α_e,   ẏ_e = −c(s)·x_e·ṡ + v_R sin α_e,
// with α_e = α − θ_P(s). The omni robot sets α_e = arctan(−k1·y_e) directly (4.22) and the
// virtual vehicle moves with ṡ of (4.23), which makes V = ½k_p(x_e² + y_e²) + ½k_θ α_e²
// non-increasing (see virtualVehicleRate()).

#include <memory>

#include "core/geometry/pose2.hpp"
#include "core/paths/path.hpp"

namespace omni::core {

/// Parameters of the Virtual-Vehicle controller; the defaults are the ch. 4.4 experiments'.
struct VirtualVehicleParams {
  double k1 = 2.5;             ///< approach gain of (4.22) [1/m], > 0
  double k2 = 2.5;             ///< along-path gain of (4.23) [1/s], > 0
  double kp = 2.0;             ///< position weight k_p = k_x = k_y of V, > 0
  double ktheta = 1.0;         ///< angle weight k_θ of V, > 0
  double desired_speed = 1.0;  ///< v_R = v_d [m/s], ≥ 0
  /// Floor of (4.23)'s denominator, in (0, 1]. See virtualVehicleRate().
  double min_denominator = 0.1;
};

/// One evaluation of the Virtual-Vehicle controller: the command and its diagnostics.
struct VirtualVehicleOutput {
  double u1 = 0.0;           ///< world-frame ẋ input of (3.5) [m/s]
  double u2 = 0.0;           ///< world-frame ẏ input of (3.5) [m/s]
  double s = 0.0;            ///< arc length of the virtual vehicle this output was computed at
  double x_e = 0.0;          ///< robot ahead of the virtual vehicle along the tangent [m]
  double y_e = 0.0;          ///< robot left of the virtual vehicle [m]
  double alpha_e = 0.0;      ///< α_e = arctan(−k1 y_e) [rad]
  double alpha = 0.0;        ///< commanded world direction α = α_e + θ_P(s), wrapped [rad]
  double theta_p = 0.0;      ///< path tangent θ_P(s) [rad]
  double curvature = 0.0;    ///< c(s) [1/m]
  double s_dot = 0.0;        ///< virtual vehicle speed ṡ of (4.23) [m/s]
  double denominator = 1.0;  ///< (4.23)'s denominator as evaluated (before the floor)
  bool denominator_limited = false;  ///< the floor min_denominator was applied
  double lyapunov = 0.0;             ///< V = ½k_p(x_e² + y_e²) + ½k_θ α_e²

  Vec2 u() const { return {u1, u2}; }
};

/// ṡ of (4.23) with the denominator as evaluated and whether its floor was applied.
struct VirtualVehicleRate {
  double s_dot = 0.0;
  double denominator = 1.0;
  bool limited = false;
};

/// The virtual vehicle's speed (4.23):
///   ṡ = (v_R cos α_e + k2·x_e) / D,   D = 1 − k1·k_θ·c·α_e / (k_p·(1 + (k1·y_e)²)).
/// Reading: the text prints "1 + …" in D. Differentiating V along the error kinematics with
/// α_e = arctan(−k1 y_e) gives the cross term −x_e·ṡ·(k_p − k1 k_θ c α_e/(1 + (k1 y_e)²)), so
/// "1 − …" is what cancels it and yields V̇ = −k_p k2 x_e² + v_R sin α_e (k_p y_e − k_θ k1 α_e
/// /(1 + (k1 y_e)²)) ≤ 0; with "+" V increases on sharply curved paths (the tests show it on
/// a circle of radius 0.6 m).
/// D can reach 0 only when |c|·k1 k_θ/k_p·max_z(arctan z/(1 + z²)) ≥ 1 (max ≈ 0.41195 at
/// z ≈ 0.7654), i.e. on paths curved more sharply than maxGuaranteedCurvature(). There D is
/// floored at min_denominator: ṡ stays finite and continuous, but V̇ ≤ 0 is then no longer
/// guaranteed; `limited` reports it.
VirtualVehicleRate virtualVehicleRate(const VirtualVehicleParams& params, double alpha_e,
                                      double x_e, double y_e, double curvature);

/// The largest |c| for which (4.23)'s denominator stays ≥ min_denominator for every y_e, so
/// that V is non-increasing everywhere on a path whose curvature never exceeds it.
double maxGuaranteedCurvature(const VirtualVehicleParams& params);

/// Lyapunov function above (4.18) with k_x = k_y = k_p: V = ½k_p(x_e² + y_e²) + ½k_θ α_e².
double virtualVehicleLyapunov(double kp, double ktheta, double x_e, double y_e, double alpha_e);

/// The Virtual-Vehicle path follower (4.22–4.23) with the world-frame inputs (3.22–3.23).
/// It owns the virtual vehicle's arc length s; step() integrates it with explicit Euler over the
/// caller's dt (zero-order hold, matching a command held for one control cycle). On an open
/// path s is clamped to [0, length]; on a closed path it wraps.
class VirtualVehicleController {
 public:
  /// Starts the virtual vehicle at the orthogonal projection of `start_position`.
  /// Throws std::invalid_argument for a null path or invalid parameters (gains not finite and
  /// > 0, desired_speed not finite and ≥ 0, min_denominator not in (0, 1]).
  VirtualVehicleController(std::shared_ptr<const Path> path, const Vec2& start_position,
                           const VirtualVehicleParams& params = {});

  /// Switches to a new path, the virtual vehicle again at the projection of `start_position`.
  void reset(std::shared_ptr<const Path> path, const Vec2& start_position);
  /// Places the virtual vehicle at arc length s (normalized to the path's range).
  void setArcLength(double s);

  /// Command for a robot at `position` with the virtual vehicle where it is; s is not advanced.
  VirtualVehicleOutput evaluate(const Vec2& position) const;
  /// Command for a robot at `position` with the virtual vehicle at arc length s (pure).
  VirtualVehicleOutput evaluateAt(const Vec2& position, double s) const;
  /// evaluate(position), then s ← s + ṡ·dt. Throws std::invalid_argument unless dt is finite
  /// and ≥ 0.
  VirtualVehicleOutput step(const Vec2& position, double dt);

  double arcLength() const { return s_; }
  const Path& path() const { return *path_; }
  const VirtualVehicleParams& params() const { return params_; }

 private:
  std::shared_ptr<const Path> path_;
  VirtualVehicleParams params_;
  double s_ = 0.0;
};

}  // namespace omni::core

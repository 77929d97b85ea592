#pragma once
// Motion: the bounded command generator every behaviour ends in.
//
// A behaviour asks for a world-frame translation velocity and either a heading (turned to by
// core's rotation PD (4.25), as path mode does) or a rotation rate. Motion then
//  1. limits the change against the previous command: |Δv| ≤ a·dt, |Δω| ≤ α·dt (a, α from
//     the params, the STOP values while braking), so the commanded speed ramps, never jumps;
//  2. turns the translation into the robot frame at the measured heading and allocates it to
//     the wheels with core's translation-priority saturation (ch. 3.5.2): every wheel within
//     ±q̇_m;
//  3. checks the result like Tactics' final guard (finite, every wheel within the limit plus
//     kWheelTolerance) and sends zero instead when it fails, reporting it.
// The previous command it ramps from is the command actually sent: the caller commits the one
// command of the cycle it sends (commit()); commands computed but not sent change nothing, so
// a behaviour may try several.
// Before the ramp, a field fence: the desired speed out of the field along x and along y is
// limited to √(a·d) (braking at a/2, leaving room for the actuators' lag), d the distance left
// to kFenceBeyond outside the outer lines, so the robot stops before it is far out (the
// arbiter's "outside" is 0.5 m beyond the lines).
// goTo() is the simple go-to-pose controller: speed min(max_speed, gain·distance,
// √(2·a·distance)) towards the target, so the robot brakes into it without overshooting.

#include <Eigen/Core>

#include "core/control/rotation_pd.hpp"
#include "core/geometry/pose2.hpp"
#include "tactics/play/play_params.hpp"

namespace omni::tactics::play {

/// Largest rotation rate headingRate() asks for [rad/s] (the wheels allow ≈ 9.7 standing).
inline constexpr double kMaxTurnRate = 6.0;
/// The fence stops the robot centre this far beyond the outer lines [m].
inline constexpr double kFenceBeyond = 0.25;

struct MotionCommand {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< robot frame (ẋ_m, ẏ_m, ω)
  Vec2 world = Vec2::Zero();  ///< the translation in the world frame
  bool unsafe = false;  ///< the guard replaced a command outside the wheel limit by zero
};

class Motion {
 public:
  explicit Motion(const PlayParams& params);

  /// Rotation rate the PD asks for to turn from the pose's heading to `heading`.
  double headingRate(const core::Pose2& pose, double measured_omega, double heading,
                     double heading_rate = 0.0) const;

  /// World velocity `v_world` with rotation rate `omega`, ramped by `acceleration`
  /// [m/s²] (and the params' angular acceleration), allocated and guarded.
  MotionCommand command(const core::Pose2& pose, const Vec2& v_world, double omega,
                        double acceleration, double dt) const;
  /// Drive to `target` and turn to `heading`, at most `max_speed`.
  MotionCommand goTo(const core::Pose2& pose, double measured_omega, const Vec2& target,
                     double heading, double max_speed, double dt) const;
  /// Towards `waypoint` at up to max_speed while the final target lies `remaining` beyond
  /// it (the braking distance counts the whole way).
  MotionCommand goVia(const core::Pose2& pose, double measured_omega, const Vec2& waypoint,
                      double remaining, double heading, double max_speed, double dt) const;
  /// Brake to a standstill at the STOP decelerations.
  MotionCommand stop(const core::Pose2& pose, double dt) const;

  /// `sent` is this cycle's command: the next cycle ramps from it.
  void commit(const MotionCommand& sent);
  /// Forget the previous command (ramp from standstill).
  void reset();

  /// The last command sent, world frame (ẋ, ẏ) and ω.
  const Vec2& lastVelocity() const { return last_v_; }
  double lastOmega() const { return last_omega_; }

 private:
  MotionCommand finish(const core::Pose2& pose, const Vec2& v_world, double omega, double a,
                       double alpha, double dt) const;

  PlayParams params_;
  core::RotationPd pd_;
  Vec2 last_v_ = Vec2::Zero();
  double last_omega_ = 0.0;
};

/// `v` with its outward components limited by the field fence (see above) for a robot at p.
Vec2 fenced(const FieldDims& field, const Vec2& p, const Vec2& v, double acceleration);
/// Rate-limits `desired` against `previous` by at most max_step in norm.
Vec2 rampVector(const Vec2& previous, const Vec2& desired, double max_step);
/// Rate-limits a scalar by at most max_step.
double rampScalar(double previous, double desired, double max_step);

}  // namespace omni::tactics::play

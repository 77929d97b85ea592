#pragma once
// The parameters of tactics' play mode and the field as the behaviours see it.
//
// Field frame (the match's contract, team6 decisions): origin at the centre spot, x along the
// length, goals at x = ±length/2. Team 0 attacks the goal at +x, team 1 the goal at −x, in
// both halves (no side switch in simulation). Everything here is world-frame SI.

#include <cstdint>

#include "core/geometry/pose2.hpp"
#include "core/kinematics/three_wheel.hpp"

namespace omni::tactics::play {

using core::Vec2;

/// The field's lines as the behaviours use them (the MSL field of field_sim's "msl").
struct FieldDims {
  double length = 18.0;
  double width = 12.0;
  double goal_width = 2.0;
  double penalty_area_depth = 2.25;
  double penalty_area_width = 6.5;
};

/// Which way a team plays.
struct Side {
  double sign = 1.0;  ///< +1: attacks +x (team 0), −1: attacks −x (team 1)
  FieldDims field{};

  static Side ofTeam(int team, const FieldDims& field = {}) {
    return {team == 0 ? 1.0 : -1.0, field};
  }
  Vec2 ownGoal() const { return {-sign * field.length / 2.0, 0.0}; }
  Vec2 opponentGoal() const { return {sign * field.length / 2.0, 0.0}; }
  /// Distance of p from the own goal line, positive inside the field.
  double depthFromOwnGoal(const Vec2& p) const { return sign * p.x() + field.length / 2.0; }
  /// p clamped into the field shrunk by margin on every side.
  Vec2 clampInside(const Vec2& p, double margin) const;
};

/// Everything play mode is configured with (tactics_config.hpp maps the keys).
struct PlayParams {
  int team = 0;
  int robot = 1;
  int goalkeeper_id = 1;  ///< 0: the team plays without a goalkeeper
  core::RobotGeometry geometry = core::RobotGeometry::fieldPlayer();
  FieldDims field{};

  // Motion
  double max_speed = 1.8;           ///< [m/s] go-to speed cap (the base reaches ≈ 2.2)
  double max_acceleration = 2.0;    ///< [m/s²] of the commanded translation
  double max_angular_acceleration = 12.0;  ///< [rad/s²] of the commanded rotation
  double stop_deceleration = 3.0;   ///< [m/s²] under STOP: 2.2 m/s reach 0 within 0.75 s
  double stop_angular_deceleration = 15.0;  ///< [rad/s²] under STOP
  double position_gain = 2.0;       ///< [1/s] go-to speed = gain · distance near the target
  double rotation_k1 = 4.15;        ///< rotation PD (4.25), as path mode's defaults
  double rotation_k2 = 0.2;

  // Ball handling
  double ball_distance = 0.29;      ///< L of point E [m] (robot centre → held ball centre)
  double approach_distance = 0.6;   ///< approach point behind the ball [m]
  double capture_speed = 0.35;      ///< final approach speed [m/s] (field_sim catches ≤ 0.5)
  double dribble_speed = 1.0;       ///< v_d of point E [m/s] (ch. 7.5.4: 1 m/s)
  double dribble_acceleration = 0.5;  ///< [m/s²] while holding the ball
  double dribble_orientation_gain = 0.2;  ///< k_θ of (7.22) (ch. 7.4)
  double dribble_path_gain = 2.5;   ///< k of (4.11) for E
  double shoot_range = 5.0;         ///< shoot at most this far from the goal line centre [m]
  int shoot_strength = 110;         ///< 1..128
  int clear_strength = 80;          ///< goalkeeper's clearance, 1..128
  int max_pass_strength = 80;       ///< 1..128
  double kick_max_speed = 10.0;     ///< ball speed of the strongest kick [m/s] (thesis ch. 2)
  double pass_arrival_speed = 1.0;  ///< ball speed wanted at the receiver [m/s]
  double rolling_deceleration = 0.4;  ///< [m/s²] of a rolling ball, for pass strengths

  // Game states
  double set_piece_distance = 3.3;  ///< opponents' distance at a set piece (rule: 3 m)
  double drop_ball_distance = 1.2;  ///< everyone at a drop ball (rule: 1 m)
  /// The taker waits this far behind the ball [m]. At 0.5 m (8 cm between bumper and ball) a
  /// taker arriving 0.2 m past its spot pushed the ball before START in 1 of ~50 kick-offs.
  double set_piece_behind = 0.7;
  std::int64_t restart_wait_ns = 7'000'000'000;  ///< opponent restart: wait at most this long

  // Team
  double role_margin = 0.5;         ///< a new assignment must be this much cheaper [m] ...
  std::int64_t role_hold_ns = 500'000'000;  ///< ... for this long to replace the current one
  std::int64_t mate_timeout_ns = 1'000'000'000;  ///< a team mate's state older than this is gone
  std::int64_t intent_period_ns = 100'000'000;   ///< team/intent at most every (10 Hz)

  /// Throws std::invalid_argument for values outside their documented ranges.
  void validate() const;
};

/// The ball speed a kick strength gives (field_sim's linear law: max speed at 128).
double kickSpeed(const PlayParams& p, int strength);
/// The weakest strength in 1..max that gives at least `speed`.
int kickStrengthFor(const PlayParams& p, double speed, int max_strength);

}  // namespace omni::tactics::play

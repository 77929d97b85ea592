#pragma once
// tactics: the robot's behaviour, world/model → robot/drive (+ team/intent). Today one
// behaviour: follow a configured reference path with core's PathFollower (thesis ch. 4:
// orthogonal projection or Virtual Vehicle translation, rotation PD under translation priority,
// the wheel-limit allocation). Game states (referee/state) and team play (team/mates) come with
// a later issue, and with them the subscriptions.
//
// Per world model:
// - Validation: a model of another team or robot, with a non-finite pose or covariance, a valid
//   ball or an obstacle with non-finite fields or a confidence outside [0, 1], a negative
//   obstacle radius, or a stamp not after the previous model's, is invalid: dropped and
//   counted (frame::kInvalidMessages); nothing changes, the next valid model is answered as if
//   the bad one never came.
// - The first valid model starts the follower at the robot's pose (a fresh projection, the
//   virtual vehicle at it).
// - Measured rotation rate for the PD: the world model carries no velocity, so ω is the
//   finite difference of the headings of the previous and this model over their stamp
//   difference, ω = wrap(θ_k − θ_{k−1}) / (t_k − t_{k−1}); 0 for the first model. This is the
//   reading rotation_pd.hpp allows for a caller without a rate sensor; it is why the default
//   derivative gain is not the thesis' (kDefaultRotationK2). The Virtual Vehicle advances by
//   the same stamp difference, at most kMaxStepS, so a gap in the world models cannot fling the
//   virtual vehicle down the path.
// - Output: a DriveCommand every valid model: the follower's robot-frame (vx, vy, ω), stamped
//   with the model's stamp, seq 1, 2, 3, ..., kick KICK_NONE. The allocation keeps every wheel
//   within the base's limit; a final guard checks the command is finite and within the limit
//   (tolerance kWheelTolerance) and would send zero instead, counting "unsafe_commands".
// - End of an open path (line, sinusoid, a path_file without path_closed): the follower
//   itself would keep driving at v_d beyond it. Once the reference point is at the path's end
//   and the robot has reached the end point (it is not behind it along the end tangent), the
//   robot has arrived: from then on the translation is 0 and only the rotation PD (no
//   translation, so the full ±q̇_m / L_w range) keeps the desired orientation of the end. It
//   stays there; a closed path never ends.
// - team/intent: role NONE, intention MOVE, target = the follower's reference point on the
//   path (Q or the virtual vehicle), at most every intent_period of stamp time (10 Hz).
// - NMPC (params.nmpc set; tactics.controller nmpc-op | nmpc-vv): core's NmpcFollower, built
//   at the first valid model's pose, replaces the PathFollower: delay compensation τ^c, one
//   Ipopt solve per model, and the PathFollower's command whenever the solve fails or runs out
//   of time. Its counters go into health (kNmpc*); the reference point and the desired
//   orientation of the end of an open path are the NmpcFollower's and its shadow fallback's.
//   The first world model, and any that comes more than kNmpcCatchUpGapS after the previous
//   one, is answered by the fallback at once, without a solve (kNmpcSkipped). In lockstep the
//   simulation waits for tactics only while its commands are fresh: before the first one, and
//   whenever one came more than robot_server's 100 ms late (a preempted process), robot_server
//   cycles zero wheels on every tick and the simulation runs ahead; answers that each take a
//   solve then stay late and are all dropped (measured: the robot never started, or stopped).
//   A gap in the models is the sign; one quick answer is in time and re-engages the lockstep.
//   In realtime a gap is a missed frame, and one cycle of the nonlinear law is harmless. Ipopt
//   is set up in the constructor for the same reason.
// Time is the world models' stamps throughout; the class reads no clock (the NMPC measures
// its own solve time with the steady clock, for statistics and its time cap only).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/control/path_follower.hpp"
#include "core/control/rotation_pd.hpp"
#include "core/nmpc/nmpc_follower.hpp"
#include "core/nmpc/nmpc_params.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "core/paths/path.hpp"
#include "frame/health_stats.hpp"
#include "msg/drive_command.h"
#include "msg/team_mate.h"
#include "msg/world_model.h"

namespace omni::tactics {

inline constexpr std::string_view kUnsafeCommands = "unsafe_commands";
/// NMPC counters (tactics.controller nmpc-op | nmpc-vv): solves, solves that did not succeed
/// (the nonlinear controller's command was sent), and of those the ones cut by the time cap
/// and the ones Ipopt failed; the slowest solve so far [µs] (a counter raised to each new
/// maximum, so its value is the maximum).
inline constexpr std::string_view kNmpcSolves = "nmpc_solves";
inline constexpr std::string_view kNmpcFallbacks = "nmpc_fallbacks";
inline constexpr std::string_view kNmpcTimeouts = "nmpc_timeouts";
inline constexpr std::string_view kNmpcFailures = "nmpc_failures";
inline constexpr std::string_view kNmpcSolveMaxUs = "nmpc_solve_max_us";
/// World models answered by the fallback without a solve (the first one, and any after a gap
/// longer than kNmpcCatchUpGapS).
inline constexpr std::string_view kNmpcSkipped = "nmpc_skipped";
/// Health figures (HealthStats::setValue) of the solve times so far [ms], refreshed every
/// kNmpcFigureEvery solves (a quantile walks core's whole histogram).
inline constexpr std::string_view kNmpcSolveMsMedian = "nmpc_solve_ms_median";
inline constexpr std::string_view kNmpcSolveMsP99 = "nmpc_solve_ms_p99";
inline constexpr std::string_view kNmpcSolveMsMax = "nmpc_solve_ms_max";
inline constexpr std::uint64_t kNmpcFigureEvery = 50;
/// A world model more than this after the previous one [s] (1.5 cycles: at least one model was
/// missed) is answered without a solve; see the NMPC notes above.
inline constexpr double kNmpcCatchUpGapS = 0.03;
/// Longest step the virtual vehicle advances by at once [s] (five 20 ms cycles).
inline constexpr double kMaxStepS = 0.1;
/// Slack of the final wheel-limit guard [m/s] (floating-point rounding of the allocation).
inline constexpr double kWheelTolerance = 1e-9;
/// The reference point counts as at the end of an open path this close to it [m].
inline constexpr double kEndTolerance = 1e-6;

/// Default rotation PD gains (4.25): the thesis' k1 = 4.15 with k2 = 0.2 instead of 3. The
/// chain reports the rate only as the heading difference of consecutive world models, whose
/// poses come from odometry one cycle old (the board reports tick k's motion only when it
/// answers tick k's drive command) extrapolated by the latest rate; with that rate the thesis'
/// k2 = 3 makes ω chatter between the wheel limits every cycle (measured in field_sim on both
/// plants, and on core's actuator model (3.19–3.21)), as core/control/rotation_pd.hpp predicts
/// for k1·k2 ≥ 1 without the actuator lag. k1·k2 = 0.83 < 1 meets that bound, and k2 > 0.0515
/// the thesis' own; the loop's slow pole −k1/(1 + k1 k2) moves from −0.31 to −2.3 1/s.
inline constexpr double kDefaultRotationK1 = 4.15;
inline constexpr double kDefaultRotationK2 = 0.2;

/// Delay compensation τ^c of the NMPC in this stack [s]. Ch. 5.5.3 predicts the state over
/// the largest delay between measurement and actuation; the thesis' 0.25 s was its solver's
/// (35–108 ms average, up to 650 ms). Here the solve is capped at 15 ms, inside the cycle, and
/// what remains is the chain's: the pose is one cycle old (odometry answered with the previous
/// command) and the command acts from the next board cycle on, two cycles in all. Predicting
/// 0.25 s ahead with the last command overshoots the eight's 0.1 m tips and the projection of
/// the predicted state jumps to the wrong side (measured on core's kinematic model: 1.46 m
/// distance error with 0.25 s, 0.11 m with 0.04 s). --set tactics.nmpc_delay=0.25 restores it.
inline constexpr double kDefaultNmpcDelay = 0.04;

/// Core's PathFollower defaults (the thesis' ch. 4.4 values) with the rotation gains above.
inline core::PathFollowerParams defaultFollowerParams() {
  core::PathFollowerParams p;
  p.rotation.k1 = kDefaultRotationK1;
  p.rotation.k2 = kDefaultRotationK2;
  return p;
}

struct TacticsParams {
  int team = 0;
  int robot = 1;
  std::shared_ptr<const core::Path> path;
  core::RobotGeometry geometry = core::RobotGeometry::fieldPlayer();
  core::PathFollowerParams follower = defaultFollowerParams();
  /// Set: the NMPC of ch. 5 (NmpcFollower) drives, with `follower` as its fallback.
  std::optional<core::NmpcParams> nmpc;
  std::int64_t intent_period_ns = 100'000'000;  ///< ≥ 0
};

struct TacticsOutput {
  std::optional<msg::DriveCommand> drive;
  std::optional<msg::TeamIntent> intent;
  std::optional<std::string> rejected;  ///< why the world model was dropped (for the log)
};

class Tactics {
 public:
  /// Counts into `health`, which must outlive the object. Throws std::invalid_argument for a
  /// bad team or robot, a null path, invalid follower parameters or a negative intent period.
  Tactics(TacticsParams params, frame::HealthStats& health);

  TacticsOutput step(const msg::WorldModel& world);

  /// Whether the robot has arrived at the end of an open path (and stands there).
  bool arrived() const { return arrived_; }
  /// The NMPC follower (after the first valid world model, with params.nmpc), else null: its
  /// solve-time statistics and counters.
  const core::NmpcFollower* nmpc() const { return nmpc_ ? &*nmpc_ : nullptr; }

 private:
  std::optional<std::string> check(const msg::WorldModel& world) const;
  bool reachedEnd(const core::Pose2& pose, double s) const;
  Eigen::Vector3d holdOrientation(const core::Pose2& pose, double measured_omega,
                                  double desired) const;
  void countNmpc(const core::NmpcFollowerOutput& o);

  TacticsParams params_;
  frame::HealthStats& health_;
  core::PathFollower follower_;
  std::optional<core::NmpcFollower> nmpc_;
  core::RotationPd hold_;
  bool started_ = false;
  bool arrived_ = false;
  std::int64_t last_stamp_ns_ = 0;
  core::Pose2 last_pose_{};
  std::uint32_t seq_ = 0;
  std::optional<std::int64_t> last_intent_ns_;
  std::uint64_t solve_max_us_ = 0;
};

}  // namespace omni::tactics

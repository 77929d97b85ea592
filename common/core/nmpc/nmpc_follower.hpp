#pragma once
// The NMPC path follower a service runs every cycle (thesis ch. 5.5): delay compensation
// (ch. 5.5.3), one NMPC solve, and the nonlinear controller of ch. 4 as the defined fallback
// whenever Ipopt fails or runs out of time. It counts both and keeps solve-time statistics.
//
// Per step(pose, ω, dt):
// 1. The state is predicted τ^c ahead with the last command sent, (5.46–5.50); the virtual
//    vehicle (Virtual Vehicle formulation) moves ahead with its last speed.
// 2. The NMPC solves from that state; its first input, as a robot-frame command, is sent
//    (ch. 5.5.3: "take the first optimal control value ū*(t + τ^c) as the current input").
// 3. The fallback PathFollower runs every cycle on the measured pose (a shadow), so its own
//    state — projection hint, virtual vehicle — is current when it is needed. If the solve
//    did not succeed its command is sent instead, the warm start is dropped, and the NMPC's
//    virtual vehicle takes the fallback's.
// Every command passes core's wheel allocation (a no-op for a solved NMPC, whose commands
// satisfy (5.53c)). Dribbling: the fallback steers R, not point E (ch. 4's controllers know
// no point E); it is the safe command, not a dribbling one.

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "core/control/path_follower.hpp"
#include "core/geometry/pose2.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/nmpc_params.hpp"
#include "core/nmpc/solve_time_stats.hpp"
#include "core/paths/path.hpp"

namespace omni::core {

/// One cycle of the NMPC follower.
struct NmpcFollowerOutput {
  Eigen::Vector3d command = Eigen::Vector3d::Zero();  ///< robot-frame (ẋ_m, ẏ_m, ω), within q̇_m
  bool fallback = false;       ///< the command is the nonlinear controller's
  NmpcStatus status = NmpcStatus::kFailed;
  int iterations = 0;
  double solve_ms = 0.0;       ///< wall-clock time of this cycle's solve [ms]
  Pose2 solved_state;          ///< the delay-compensated state the NMPC solved from
  double solved_reference = 0.0;  ///< the reference_s it was solved with
  double s = 0.0;              ///< reference point now: Q of the pose, or the virtual vehicle
  double lateral_error = 0.0;  ///< signed distance of the pose from the path (fallback's view)
  PathFollowerOutput nonlinear;  ///< the shadow fallback's output this cycle
};

/// NMPC with delay compensation and fallback; one object per robot and path.
class NmpcFollower {
 public:
  /// `fallback` configures the nonlinear controller (its geometry is nmpc.geometry). Throws
  /// std::invalid_argument for a null path or invalid parameters of either controller.
  NmpcFollower(std::shared_ptr<const Path> path, const Pose2& start, const NmpcParams& nmpc,
               const PathFollowerParams& fallback);

  /// Starts over on `path` from `start`: a fresh fallback, reference and warm start, no last
  /// command (the statistics and counters are kept). The NMPC stays bound to the path it was
  /// built with: a different path throws std::invalid_argument.
  void reset(const std::shared_ptr<const Path>& path, const Pose2& start);

  /// One control cycle for the measured pose and rotation rate; dt [s] ≥ 0 is the time since
  /// the previous cycle (it shifts the warm start and advances the virtual vehicles). With
  /// solve = false the cycle sends the nonlinear command at once, without a solve (status
  /// kSkipped; not a fallback, not in the solve statistics; the warm start is kept).
  NmpcFollowerOutput step(const Pose2& pose, double measured_omega, double dt, bool solve = true);

  const SolveTimeStats& solveTimes() const { return times_; }
  std::uint64_t solves() const { return times_.count(); }
  std::uint64_t fallbacks() const { return fallbacks_; }
  std::uint64_t failures() const { return failures_; }
  std::uint64_t timeouts() const { return timeouts_; }
  std::uint64_t skipped() const { return skipped_; }

  const NmpcParams& params() const { return controller_.params(); }
  const Path& path() const { return *path_; }

 private:
  std::shared_ptr<const Path> path_;
  NmpcController controller_;
  PathFollower fallback_;
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero();
  double reference_s_ = 0.0;  // projection hint, or the NMPC's virtual vehicle
  double reference_rate_ = 0.0;
  SolveTimeStats times_;
  std::uint64_t fallbacks_ = 0;
  std::uint64_t failures_ = 0;
  std::uint64_t timeouts_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace omni::core

#pragma once
// One NMPC step (thesis ch. 5.5): solve the open-loop problem (5.51–5.53) from a state with
// Ipopt and return the first input as a robot-frame command. Ipopt stays behind a pimpl:
// this header needs only Eigen.

#include <memory>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "core/nmpc/nmpc_params.hpp"
#include "core/nmpc/nmpc_prediction.hpp"
#include "core/paths/path.hpp"

namespace omni::core {

/// How a solve ended.
enum class NmpcStatus {
  kSolved,   ///< Ipopt converged (to tol, or to its acceptable level)
  kFailed,   ///< any other Ipopt outcome (iteration limit, infeasible, evaluation errors)
  kTimeOut,  ///< Ipopt stopped at max_cpu_time
  kSkipped,  ///< no solve: the caller asked for the nonlinear command (NmpcFollower::step)
};

/// The outcome of one solve. command, inputs and prediction are meaningful only when solved.
struct NmpcResult {
  NmpcStatus status = NmpcStatus::kFailed;
  int ipopt_status = 0;     ///< Ipopt's ApplicationReturnStatus, for diagnostics
  int iterations = 0;       ///< Ipopt iterations
  double solve_time = 0.0;  ///< wall-clock time of the Ipopt call [s]
  /// Robot-frame (ẋ_m, ẏ_m, ω) of the first step: u_e(0) through (5.22–5.23)/(5.34) at the
  /// solved state; its wheel speeds satisfy (5.53c).
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  Eigen::VectorXd inputs;    ///< u_e(0..N_c−1), stacked
  NmpcPrediction prediction;  ///< trajectory of the solution
  double reference_s = 0.0;  ///< arc length of the start's reference point
  double s_dot = 0.0;        ///< the reference's rate over the first step [m/s]

  bool solved() const { return status == NmpcStatus::kSolved; }
};

/// The NMPC solver for one robot and path. It keeps the previous solution (inputs and Ipopt's
/// multipliers) to warm-start the next solve when params.warm_start is set.
class NmpcController {
 public:
  /// Throws std::invalid_argument for a null path or parameters validate() rejects, and
  /// std::runtime_error if Ipopt cannot be initialised.
  NmpcController(const NmpcParams& params, std::shared_ptr<const Path> path);
  ~NmpcController();
  NmpcController(const NmpcController&) = delete;
  NmpcController& operator=(const NmpcController&) = delete;

  /// Solves from `state`; reference_s is the projection hint (orthogonal projection) or the
  /// virtual vehicle's arc length (Virtual Vehicle). A failed or timed-out solve clears the
  /// warm start.
  NmpcResult solve(const Pose2& state, double reference_s);

  /// Moves the stored solution forward by `elapsed` seconds (≥ 0) for the next solve: each
  /// step's input becomes the mean of the previous piecewise-constant inputs over the step
  /// shifted by `elapsed`, the last one held (5.53b).
  void shiftWarmStart(double elapsed);
  /// Forgets the stored solution; the next solve starts cold (all inputs 0).
  void resetWarmStart();
  bool hasWarmStart() const;

  const NmpcParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omni::core

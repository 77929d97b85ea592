#pragma once
// The nonlinear program one NMPC step solves (thesis (5.51–5.53)), with its exact first and
// second derivatives, independent of the solver: Ipopt's adapter calls it, the tests check it.

#include <memory>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "core/nmpc/nmpc_params.hpp"
#include "core/nmpc/nmpc_prediction.hpp"
#include "core/paths/path.hpp"

namespace omni::core {

/// The single-shooting NLP: variables are the error inputs u_e of the N_c control steps,
/// stacked (u_e(0), u_e(1), …); the objective is J of (5.52); the constraints are the wheel
/// speeds of every predicted step (5.53c) and the terminal constraints (5.31–5.32) /
/// (5.44–5.45). Derivatives come from forward automatic differentiation of the same model
/// (exact up to the path's curvature derivatives, which are central differences).
/// Evaluations at the same x are cached, as a solver asks for f, g and their derivatives in
/// turn. Not thread-safe; one object per controller.
class NmpcProblem {
 public:
  /// Throws std::invalid_argument for a null path or parameters validate() rejects.
  NmpcProblem(const NmpcParams& params, std::shared_ptr<const Path> path);
  ~NmpcProblem();
  NmpcProblem(const NmpcProblem&) = delete;
  NmpcProblem& operator=(const NmpcProblem&) = delete;

  /// The state the prediction starts from: the robot pose and the reference's arc length
  /// (orthogonal projection: a hint for the projection, e.g. the previous Q; Virtual Vehicle:
  /// the virtual vehicle's s). Throws std::invalid_argument for non-finite values.
  void setInitialState(const Pose2& pose, double reference_s);
  /// Arc length of the start's reference point (Q of the start, or the virtual vehicle).
  double initialReference() const;

  int variables() const;
  int constraints() const;
  /// Bounds of u_e: |u_lat| ≤ kMaxSinAlphaE·v_R; |u_e1| (Virtual Vehicle) within 2(v_R + q̇_m),
  /// a box the wheel constraints never reach; u_rot unbounded (±2e19, Ipopt's infinity).
  void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// Wheel speeds within ±q̇_m; the terminal lateral input within ±kMaxSinAlphaE.
  void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;

  /// Each returns false when x cannot be evaluated (a non-finite value).
  bool objective(const Eigen::VectorXd& x, double& f);
  bool constraintValues(const Eigen::VectorXd& x, Eigen::VectorXd& g);
  bool gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad);
  /// Dense m×n Jacobian of the constraints.
  bool jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac);
  /// Dense n×n Hessian of σ·J + Σ λ_i g_i.
  bool hessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
               Eigen::MatrixXd& h);
  /// The trajectory x predicts.
  NmpcPrediction predict(const Eigen::VectorXd& x);

  const NmpcParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace omni::core

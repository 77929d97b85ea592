#pragma once
// Private to the nmpc module (included only by nmpc_controller.cpp): NmpcProblem as an
// Ipopt TNLP. This is the one header of the module that includes Ipopt.

#include <Eigen/Core>
#include <IpTNLP.hpp>

#include "core/nmpc/nmpc_problem.hpp"

namespace omni::core::nmpc_detail {

/// Dense TNLP over an NmpcProblem, with the starting point (and, for warm starts, the
/// multipliers) set before each solve and the solution kept after it.
class IpoptAdapter final : public Ipopt::TNLP {
 public:
  IpoptAdapter(NmpcProblem& problem, bool exact_hessian)
      : problem_(problem), exact_hessian_(exact_hessian) {}

  /// Primal start, and multipliers (empty vectors: none, Ipopt's defaults are used).
  void setStart(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                const Eigen::VectorXd& z_lower, const Eigen::VectorXd& z_upper);

  /// CPU-time budget of the next solve [s] on the calling thread's CPU clock, from now:
  /// intermediate_callback stops Ipopt once it is spent (User_Requested_Stop). deadlineHit()
  /// tells that stop from others.
  void setDeadline(double cpu_seconds) {
    deadline_ = threadCpuSeconds() + cpu_seconds;
    deadline_hit_ = false;
  }
  /// CPU time of the calling thread [s] (CLOCK_THREAD_CPUTIME_ID: nanosecond resolution, not
  /// advanced while the thread is preempted).
  static double threadCpuSeconds();
  bool deadlineHit() const { return deadline_hit_; }

  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  const Eigen::VectorXd& zLower() const { return z_lower_; }
  const Eigen::VectorXd& zUpper() const { return z_upper_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  NmpcProblem& problem_;
  bool exact_hessian_;
  double deadline_ = 0.0;
  bool deadline_hit_ = false;
  Eigen::VectorXd start_x_;
  Eigen::VectorXd start_lambda_;
  Eigen::VectorXd start_z_lower_;
  Eigen::VectorXd start_z_upper_;
  Eigen::VectorXd x_;
  Eigen::VectorXd lambda_;
  Eigen::VectorXd z_lower_;
  Eigen::VectorXd z_upper_;
  Eigen::VectorXd scratch_;
  Eigen::VectorXd values_;
  Eigen::MatrixXd matrix_;
};

}  // namespace omni::core::nmpc_detail

#include "core/nmpc/ipopt_adapter.hpp"

#include <time.h>

namespace omni::core::nmpc_detail {

using Ipopt::Index;
using Ipopt::Number;

void IpoptAdapter::setStart(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                            const Eigen::VectorXd& z_lower, const Eigen::VectorXd& z_upper) {
  start_x_ = x;
  start_lambda_ = lambda;
  start_z_lower_ = z_lower;
  start_z_upper_ = z_upper;
}

bool IpoptAdapter::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                IndexStyleEnum& index_style) {
  n = problem_.variables();
  m = problem_.constraints();
  nnz_jac_g = n * m;
  nnz_h_lag = exact_hessian_ ? n * (n + 1) / 2 : 0;
  index_style = C_STYLE;
  return true;
}

bool IpoptAdapter::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                                   Number* g_u) {
  Eigen::VectorXd lo;
  Eigen::VectorXd hi;
  problem_.variableBounds(lo, hi);
  Eigen::Map<Eigen::VectorXd>(x_l, n) = lo;
  Eigen::Map<Eigen::VectorXd>(x_u, n) = hi;
  problem_.constraintBounds(lo, hi);
  Eigen::Map<Eigen::VectorXd>(g_l, m) = lo;
  Eigen::Map<Eigen::VectorXd>(g_u, m) = hi;
  return true;
}

bool IpoptAdapter::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L,
                                      Number* z_U, Index m, bool init_lambda, Number* lambda) {
  if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = start_x_;
  if (init_z) {
    const bool have = start_z_lower_.size() == n && start_z_upper_.size() == n;
    Eigen::Map<Eigen::VectorXd>(z_L, n) = have ? start_z_lower_ : Eigen::VectorXd::Ones(n);
    Eigen::Map<Eigen::VectorXd>(z_U, n) = have ? start_z_upper_ : Eigen::VectorXd::Ones(n);
  }
  if (init_lambda) {
    Eigen::Map<Eigen::VectorXd>(lambda, m) =
        start_lambda_.size() == m ? start_lambda_ : Eigen::VectorXd::Zero(m);
  }
  return true;
}

bool IpoptAdapter::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  scratch_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  return problem_.objective(scratch_, obj_value);
}

bool IpoptAdapter::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  scratch_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (!problem_.gradient(scratch_, values_)) return false;
  Eigen::Map<Eigen::VectorXd>(grad_f, n) = values_;
  return true;
}

bool IpoptAdapter::eval_g(Index n, const Number* x, bool, Index m, Number* g) {
  scratch_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (!problem_.constraintValues(scratch_, values_)) return false;
  Eigen::Map<Eigen::VectorXd>(g, m) = values_;
  return true;
}

bool IpoptAdapter::eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow,
                              Index* jCol, Number* values) {
  if (values == nullptr) {
    Index k = 0;
    for (Index r = 0; r < m; ++r) {
      for (Index c = 0; c < n; ++c, ++k) {
        iRow[k] = r;
        jCol[k] = c;
      }
    }
    return true;
  }
  scratch_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (!problem_.jacobian(scratch_, matrix_)) return false;
  Index k = 0;
  for (Index r = 0; r < m; ++r) {
    for (Index c = 0; c < n; ++c, ++k) values[k] = matrix_(r, c);
  }
  return true;
}

bool IpoptAdapter::eval_h(Index n, const Number* x, bool, Number obj_factor, Index m,
                          const Number* lambda, bool, Index, Index* iRow, Index* jCol,
                          Number* values) {
  if (!exact_hessian_) return false;
  if (values == nullptr) {
    Index k = 0;
    for (Index r = 0; r < n; ++r) {
      for (Index c = 0; c <= r; ++c, ++k) {
        iRow[k] = r;
        jCol[k] = c;
      }
    }
    return true;
  }
  scratch_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  const Eigen::VectorXd multipliers = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  if (!problem_.hessian(scratch_, obj_factor, multipliers, matrix_)) return false;
  Index k = 0;
  for (Index r = 0; r < n; ++r) {
    for (Index c = 0; c <= r; ++c, ++k) values[k] = matrix_(r, c);
  }
  return true;
}

void IpoptAdapter::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x,
                                     const Number* z_L, const Number* z_U, Index m,
                                     const Number*, const Number* lambda, Number,
                                     const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  z_lower_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
  z_upper_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
  lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
}

double IpoptAdapter::threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

bool IpoptAdapter::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number,
                                         Number, Number, Number, Number, Number, Index,
                                         const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  if (threadCpuSeconds() < deadline_) return true;
  deadline_hit_ = true;
  return false;
}

}  // namespace omni::core::nmpc_detail

#include "core/nmpc/nmpc_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "core/nmpc/ipopt_adapter.hpp"
#include "core/nmpc/nmpc_problem.hpp"

namespace omni::core {

struct NmpcController::Impl {
  NmpcParams params;
  NmpcProblem problem;
  Ipopt::SmartPtr<nmpc_detail::IpoptAdapter> adapter;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool has_warm = false;
  Eigen::VectorXd warm_x;
  Eigen::VectorXd warm_lambda;
  Eigen::VectorXd warm_z_lower;
  Eigen::VectorXd warm_z_upper;

  Impl(const NmpcParams& p, std::shared_ptr<const Path> path)
      : params(p), problem(p, std::move(path)) {
    adapter = new nmpc_detail::IpoptAdapter(problem, p.hessian == NmpcHessian::kExact);
    app = IpoptApplicationFactory();
    Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
    bool ok = true;
    ok &= o->SetStringValue("sb", "yes");  // no banner: core prints nothing
    ok &= o->SetIntegerValue("print_level", 0);
    ok &= o->SetStringValue("hessian_approximation",
                            p.hessian == NmpcHessian::kExact ? "exact" : "limited-memory");
    // Measured fastest for this problem (shared/reference/IPOPT.md): one factorisation and
    // few solves per iteration.
    ok &= o->SetStringValue("mu_strategy", "monotone");
    ok &= o->SetNumericValue("mu_init", p.mu_init);
    ok &= o->SetNumericValue("tol", p.tolerance);
    ok &= o->SetIntegerValue("max_iter", p.max_iterations);
    ok &= o->SetNumericValue("max_cpu_time", p.max_cpu_time);
    if (p.warm_start) {
      ok &= o->SetStringValue("warm_start_init_point", "yes");
      ok &= o->SetNumericValue("warm_start_bound_push", 1e-6);
      ok &= o->SetNumericValue("warm_start_mult_bound_push", 1e-6);
    }
    // Initialise from these options only, never from an ipopt.opt in the working directory.
    if (!ok || app->Initialize("") != Ipopt::Solve_Succeeded) {
      throw std::runtime_error("NmpcController: Ipopt rejected its options");
    }
  }

  Eigen::VectorXd coldStart() const { return Eigen::VectorXd::Zero(problem.variables()); }
};

NmpcController::NmpcController(const NmpcParams& params, std::shared_ptr<const Path> path)
    : impl_(std::make_unique<Impl>(params, std::move(path))) {}

NmpcController::~NmpcController() = default;

const NmpcParams& NmpcController::params() const { return impl_->params; }
bool NmpcController::hasWarmStart() const { return impl_->has_warm; }

void NmpcController::resetWarmStart() { impl_->has_warm = false; }

void NmpcController::shiftWarmStart(double elapsed) {
  if (!(elapsed >= 0.0) || !std::isfinite(elapsed)) {
    throw std::invalid_argument("NmpcController::shiftWarmStart: elapsed must be finite and >= 0");
  }
  Impl& d = *impl_;
  if (!d.has_warm) return;
  const int n_u = d.params.dimension();
  const int steps = d.params.control_steps;
  const double tau = d.params.tau;
  const Eigen::VectorXd old = d.warm_x;
  const auto input = [&](int j) { return old.segment(std::min(j, steps - 1) * n_u, n_u); };
  for (int j = 0; j < steps; ++j) {
    // Mean of the old inputs over [jτ + elapsed, (j+1)τ + elapsed].
    const double t0 = j * tau + elapsed;
    const double t1 = t0 + tau;
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(n_u);
    double t = t0;
    while (t < t1 - 1e-12) {
      const int k = static_cast<int>(std::floor(t / tau + 1e-12));
      const double end = std::min(t1, (k + 1) * tau);
      mean += (end - t) / tau * input(k);
      t = end;
    }
    d.warm_x.segment(j * n_u, n_u) = mean;
  }
}

NmpcResult NmpcController::solve(const Pose2& state, double reference_s) {
  Impl& d = *impl_;
  d.problem.setInitialState(state, reference_s);
  NmpcResult result;
  result.reference_s = d.problem.initialReference();
  if (d.has_warm) {
    d.adapter->setStart(d.warm_x, d.warm_lambda, d.warm_z_lower, d.warm_z_upper);
  } else {
    d.adapter->setStart(d.coldStart(), {}, {}, {});
  }
  const auto t0 = std::chrono::steady_clock::now();
  // The CPU-time cap is enforced twice: by Ipopt's max_cpu_time (the process's user time, via
  // getrusage, which advances in scheduler ticks) and at every iteration on this thread's CPU
  // clock (nanoseconds). CPU time, not wall time: a preempted solve has not used the budget.
  d.adapter->setDeadline(d.params.max_cpu_time);
  const Ipopt::ApplicationReturnStatus status =
      d.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(d.adapter)));
  const auto t1 = std::chrono::steady_clock::now();
  result.solve_time = std::chrono::duration<double>(t1 - t0).count();
  result.ipopt_status = static_cast<int>(status);
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = d.app->Statistics(); IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      result.status = NmpcStatus::kSolved;
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      result.status = NmpcStatus::kTimeOut;
      break;
    case Ipopt::User_Requested_Stop:
      result.status = d.adapter->deadlineHit() ? NmpcStatus::kTimeOut : NmpcStatus::kFailed;
      break;
    default:
      result.status = NmpcStatus::kFailed;
      break;
  }
  if (result.solved() && d.adapter->x().size() == d.problem.variables()) {
    result.inputs = d.adapter->x();
    result.prediction = d.problem.predict(result.inputs);
    if (result.prediction.commands.empty() || !result.inputs.allFinite() ||
        !result.prediction.commands.front().allFinite()) {
      result.status = NmpcStatus::kFailed;
    } else {
      result.command = result.prediction.commands.front();
      result.s_dot = result.prediction.s_dot.front();
    }
  } else if (result.solved()) {
    result.status = NmpcStatus::kFailed;
  }
  if (result.solved()) {
    d.has_warm = d.params.warm_start;
    d.warm_x = d.adapter->x();
    d.warm_lambda = d.adapter->lambda();
    d.warm_z_lower = d.adapter->zLower();
    d.warm_z_upper = d.adapter->zUpper();
  } else {
    d.has_warm = false;
  }
  return result;
}

}  // namespace omni::core

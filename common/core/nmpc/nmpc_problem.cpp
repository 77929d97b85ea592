#include "core/nmpc/nmpc_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <unsupported/Eigen/AutoDiff>

#include "core/kinematics/three_wheel.hpp"
#include "core/nmpc/dual_number.hpp"
#include "core/nmpc/shooting_model.hpp"

namespace omni::core {
namespace {

constexpr int kMaxVariables = 3 * kMaxHorizonSteps;
// Fixed-capacity derivative vectors: no heap allocation inside the differentiated model.
using Derivatives = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVariables, 1>;
using Ad1 = Eigen::AutoDiffScalar<Derivatives>;
// One Hessian column per pass: the gradient over dual numbers along one direction.
using DualDerivatives =
    Eigen::Matrix<nmpc_detail::Dual, Eigen::Dynamic, 1, 0, kMaxVariables, 1>;
using Ad2 = Eigen::AutoDiffScalar<DualDerivatives>;

}  // namespace

namespace {

// The rotation rate the wheels leave in every translation direction at speed v_R,
// (q̇_m − v_R)/L_w: each wheel's translation part is at most v_R. (4.29)'s θ̇_d reaches 80 rad/s
// at the eight's tips; unsaturated, R's penalty on ω_d − ω would outweigh every path error and
// the optimiser would give up the translation direction for rotation (measured: 0.8 m errors).
double reachableRotationRate(const NmpcParams& p) {
  return std::max(0.0, p.geometry.max_wheel_speed - p.desired_speed) / p.geometry.wheel_distance;
}

}  // namespace

struct NmpcProblem::Impl {
  NmpcParams params;
  std::shared_ptr<const Path> path;
  nmpc_detail::Layout layout;
  Eigen::Matrix3d jm;
  nmpc_detail::ReferenceJets refs;
  Pose2 start;
  double start_s = 0.0;
  bool has_start = false;

  // Cache of the recording pass (values) and of the first-derivative pass.
  Eigen::VectorXd x_values;
  bool values_ok = false;
  double f = 0.0;
  Eigen::VectorXd g;
  Eigen::VectorXd x_first;
  bool first_ok = false;
  Eigen::VectorXd grad;
  Eigen::MatrixXd jac;

  Impl(const NmpcParams& p, std::shared_ptr<const Path> path_in)
      : params(p),
        path(std::move(path_in)),
        layout{p.horizon_steps, p.control_steps, p.dimension()},
        jm(robotInverseJacobian(p.geometry)),
        refs(*path, p.orientation == OrientationMode::kCurvature) {}

  void requireStart() const {
    if (!has_start) throw std::logic_error("NmpcProblem: setInitialState() was not called");
  }

  bool ensureValues(const Eigen::VectorXd& x) {
    requireStart();
    if (x_values.size() == x.size() && x_values == x) return values_ok;
    x_values = x;
    g.resize(layout.constraints());
    refs.record();
    double objective = 0.0;
    values_ok = nmpc_detail::evaluateShooting<double>(params, layout, jm, start, start_s, refs,
                                                      x.data(), objective, g.data(), nullptr) &&
                g.allFinite();
    refs.replay();
    f = objective;
    x_first.resize(0);
    return values_ok;
  }

  bool ensureFirst(const Eigen::VectorXd& x) {
    if (!ensureValues(x)) return false;
    if (x_first.size() == x.size() && x_first == x) return first_ok;
    x_first = x;
    const int n = layout.variables();
    const int m = layout.constraints();
    std::vector<Ad1> u(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) u[static_cast<std::size_t>(i)] = Ad1(x[i], n, i);
    std::vector<Ad1> gad(static_cast<std::size_t>(m));
    Ad1 objective;
    first_ok = nmpc_detail::evaluateShooting<Ad1>(params, layout, jm, start, start_s, refs,
                                                  u.data(), objective, gad.data(), nullptr);
    grad = Eigen::VectorXd::Zero(n);
    jac = Eigen::MatrixXd::Zero(m, n);
    if (objective.derivatives().size() == n) grad = objective.derivatives();
    for (int r = 0; r < m; ++r) {
      const Derivatives& d = gad[static_cast<std::size_t>(r)].derivatives();
      if (d.size() == n) jac.row(r) = d.transpose();
    }
    first_ok = first_ok && grad.allFinite() && jac.allFinite();
    return first_ok;
  }
};

NmpcProblem::NmpcProblem(const NmpcParams& params, std::shared_ptr<const Path> path) {
  if (!path) throw std::invalid_argument("NmpcProblem: path must not be null");
  validate(params);
  impl_ = std::make_unique<Impl>(params, std::move(path));
}

NmpcProblem::~NmpcProblem() = default;

void NmpcProblem::setInitialState(const Pose2& pose, double reference_s) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) ||
      !std::isfinite(reference_s)) {
    throw std::invalid_argument("NmpcProblem::setInitialState: pose and reference_s must be finite");
  }
  Impl& d = *impl_;
  d.start = pose;
  const bool higher = d.params.orientation == OrientationMode::kCurvature;
  double s = reference_s;
  if (d.params.formulation == NmpcFormulation::kOrthogonalProjection) {
    Vec2 p = pose.position();
    if (d.params.dribbling) p += d.params.dribble_distance * unitVector(pose.theta);
    s = d.path->project(p, d.path->normalize(reference_s)).point.s;
  }
  d.start_s = s;
  d.refs.setInitial(pathJet(*d.path, s, higher), d.params.horizon_steps);
  std::vector<double> omega_reference;
  if (higher) {
    // (4.29) θ̇_d along the nominal reference motion (shooting_model.hpp).
    const double v = d.params.desired_speed;
    const double a_v2 = d.params.curvature_coefficient * v * v;
    const double omega_max = reachableRotationRate(d.params);
    for (int j = 0; j <= d.params.horizon_steps; ++j) {
      const PathJet jet = pathJet(*d.path, s + j * d.params.tau * v, false);
      omega_reference.push_back(
          std::clamp(v * (jet.curvature + a_v2 * jet.dc), -omega_max, omega_max));
    }
  }
  d.refs.setOmegaReference(std::move(omega_reference));
  d.has_start = true;
  d.x_values.resize(0);
  d.x_first.resize(0);
}

double NmpcProblem::initialReference() const { return impl_->start_s; }
int NmpcProblem::variables() const { return impl_->layout.variables(); }
int NmpcProblem::constraints() const { return impl_->layout.constraints(); }
const NmpcParams& NmpcProblem::params() const { return impl_->params; }

void NmpcProblem::variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const NmpcParams& p = impl_->params;
  const int n_u = p.dimension();
  const double v = p.desired_speed;
  // u_rot = ω_d − ω has no box: ω_d follows the path (tens of rad/s at a tight turn with the
  // curvature-led θ_d) and the wheel constraints already bound ω. 2e19 is Ipopt's "no bound".
  const double omega_box = 2e19;
  Eigen::VectorXd lo(n_u);
  Eigen::VectorXd hi(n_u);
  if (p.formulation == NmpcFormulation::kOrthogonalProjection) {
    hi << kMaxSinAlphaE * v, omega_box;
  } else {
    hi << 2.0 * (v + p.geometry.max_wheel_speed), kMaxSinAlphaE * v, omega_box;
  }
  lo = -hi;
  const int n = variables();
  lower.resize(n);
  upper.resize(n);
  for (int j = 0; j < p.control_steps; ++j) {
    lower.segment(j * n_u, n_u) = lo;
    upper.segment(j * n_u, n_u) = hi;
  }
}

void NmpcProblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  const int m = constraints();
  upper = Eigen::VectorXd::Constant(m, impl_->params.geometry.max_wheel_speed);
  upper[impl_->layout.terminalLateral()] = kMaxSinAlphaE;
  lower = -upper;
}

bool NmpcProblem::objective(const Eigen::VectorXd& x, double& f) {
  if (!impl_->ensureValues(x)) return false;
  f = impl_->f;
  return true;
}

bool NmpcProblem::constraintValues(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  if (!impl_->ensureValues(x)) return false;
  g = impl_->g;
  return true;
}

bool NmpcProblem::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
  if (!impl_->ensureFirst(x)) return false;
  grad = impl_->grad;
  return true;
}

bool NmpcProblem::jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
  if (!impl_->ensureFirst(x)) return false;
  jac = impl_->jac;
  return true;
}

bool NmpcProblem::hessian(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda,
                          Eigen::MatrixXd& h) {
  Impl& d = *impl_;
  if (!d.ensureValues(x)) return false;
  const int n = d.layout.variables();
  const int m = d.layout.constraints();
  h = Eigen::MatrixXd::Zero(n, n);
  std::vector<Ad2> u(static_cast<std::size_t>(n));
  std::vector<Ad2> gad(static_cast<std::size_t>(m));
  for (int col = 0; col < n; ++col) {
    for (int i = 0; i < n; ++i) {
      DualDerivatives unit = DualDerivatives::Zero(n);
      unit[i] = nmpc_detail::Dual(1.0);
      u[static_cast<std::size_t>(i)] = Ad2(nmpc_detail::Dual(x[i], i == col ? 1.0 : 0.0), unit);
    }
    Ad2 objective;
    if (!nmpc_detail::evaluateShooting<Ad2>(d.params, d.layout, d.jm, d.start, d.start_s, d.refs,
                                            u.data(), objective, gad.data(), nullptr)) {
      return false;
    }
    DualDerivatives gradient = objective.derivatives() * nmpc_detail::Dual(sigma);
    for (int r = 0; r < m; ++r) {
      const DualDerivatives& row = gad[static_cast<std::size_t>(r)].derivatives();
      if (row.size() == n) gradient += row * nmpc_detail::Dual(lambda[r]);
    }
    if (gradient.size() != n) continue;
    for (int i = 0; i < n; ++i) h(i, col) = gradient[i].d;
  }
  h = 0.5 * (h + h.transpose()).eval();
  return h.allFinite();
}

NmpcPrediction NmpcProblem::predict(const Eigen::VectorXd& x) {
  Impl& d = *impl_;
  d.requireStart();
  NmpcPrediction trace;
  d.refs.record();
  double objective = 0.0;
  nmpc_detail::evaluateShooting<double>(d.params, d.layout, d.jm, d.start, d.start_s, d.refs,
                                        x.data(), objective, nullptr, &trace);
  d.refs.replay();
  d.x_values.resize(0);  // the jets now belong to this x; re-record on the next evaluation
  d.x_first.resize(0);
  return trace;
}

}  // namespace omni::core

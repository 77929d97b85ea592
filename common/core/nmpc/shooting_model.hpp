#pragma once
// The single-shooting model of the NMPC (thesis (5.51–5.53)), templated on the scalar so the
// same code gives values (double), exact first derivatives and exact second derivatives
// (forward automatic differentiation). Internal to the nmpc module: NmpcProblem is its user.
//
// Prediction: the inputs u_e of step j are turned into the robot-frame velocity they ask for
// at the step's start (direction α = α_e + θ_P with sin α_e = u_lat/v_R, ω = ω_d − u_rot), that
// velocity is held over τ and integrated exactly (5.46–5.50), and the errors are read off the
// path at the new pose ("taking the updated robot states as well as the reference path ... the
// error values ... can be obtained", ch. 5.5.2). Holding the robot-frame velocity is what the
// drive chain does with a command, so the prediction is the robot's own motion.
//
// Readings:
// - J of (5.52) is the plain sum over the steps (no factor τ), as printed.
// - (5.45) as printed multiplies path-frame errors by the robot Jacobian and omits v_R cos α_e;
//   the wheel speeds only depend on the robot's velocity, so the terminal wheel constraints of
//   both formulations are those of the velocity the terminal controller commands, through
//   (5.34): direction α_e^L = arcsin(u_lat^L / v_R) against θ_P, speed v_R, ω = ω_d^L − u_rot^L.
//   κ then sets only ṡ^L (and through it ω_d^L).
// - (5.31)/(5.44) are bounded by ±kMaxSinAlphaE instead of ±1 so that cos α_e^L stays away
//   from its infinite slope.
// - ω_d, the desired rotation rate in u_rot = ω_d − ω, is a reference signal, not a function
//   of the decisions: θ̇_d of θ_d = θ_P + a·c·v_d² (4.29) along the nominal reference motion,
//   the start's reference point moving at v_d, ω_d(j) = v_d·(c + a·v_d²·c') at s_0 + j·τ·v_d;
//   0 for a constant θ_d. Taken along the predicted reference instead (ṡ of (4.4) or of the
//   virtual vehicle), ω_d reaches hundreds of rad/s at the eight's tips (1/(1 − c·y_e) → ∞)
//   and R's penalty on ω_d − ω then steers the robot off the path to lower ω_d (measured).
//   ω_d is also saturated to (q̇_m − v_R)/L_w, the rotation the wheels allow in every direction
//   (nmpc_problem.cpp, reachableRotationRate()).
// - Dribbling (ch. 7.4): point E = R + L(cos θ, sin θ) is projected and moves at v_E along
//   α_e + θ_P; the robot's velocity follows from (7.26–7.27), which in the robot frame is
//   v_R^m = v_E^m − (0, L·ω).

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/control/orthogonal_projection.hpp"
#include "core/geometry/pose2.hpp"
#include "core/nmpc/exact_discretization.hpp"
#include "core/nmpc/local_path.hpp"
#include "core/nmpc/nmpc_params.hpp"
#include "core/nmpc/nmpc_prediction.hpp"
#include "core/paths/path.hpp"

namespace omni::core::nmpc_detail {

using omni::core::valueOfScalar;

/// Sizes and index layout of the NLP: n = N_c·n_u inputs; m = 3N stage wheel constraints
/// (3j + i: wheel i over step j), 3 terminal wheel constraints and the terminal
/// lateral-input constraint (5.31)/(5.44).
struct Layout {
  int steps;          ///< N
  int control_steps;  ///< N_c
  int inputs;         ///< n_u (= the formulation's dimension)
  int variables() const { return control_steps * inputs; }
  int constraints() const { return 3 * steps + 4; }
  int terminalWheel(int i) const { return 3 * steps + i; }
  int terminalLateral() const { return 3 * steps + 3; }
};

/// The path references of one evaluation. A recording pass (double) projects and stores one
/// jet per step; the differentiating passes at the same point replay them, so the path is
/// searched once per point, never inside the derivative arithmetic.
class ReferenceJets {
 public:
  ReferenceJets(const Path& path, bool higher_order) : path_(&path), higher_(higher_order) {}

  /// Jet of step 0 (the initial state's reference), kept across evaluations; a new initial
  /// state also forgets the orientation-error offsets (orientationError()).
  void setInitial(const PathJet& jet, int steps) {
    initial_ = jet;
    offsets_.assign(static_cast<std::size_t>(steps + 1), std::nullopt);
  }
  std::optional<double>& wrapOffset(int j) { return offsets_[static_cast<std::size_t>(j)]; }
  /// ω_d of step j (the reference signal, see the file comment), j = 0..N.
  void setOmegaReference(std::vector<double> omega) { omega_reference_ = std::move(omega); }
  double omegaReference(int j) const {
    return omega_reference_.empty() ? 0.0 : omega_reference_[static_cast<std::size_t>(j)];
  }
  void record() { recording_ = true; jets_.clear(); }
  void replay() { recording_ = false; }

  /// Jet at the projection of point p (orthogonal projection), step j ≥ 1 searched near guess.
  const PathJet& projection(int j, const Vec2& p, double guess) {
    if (j == 0) return initial_;
    if (recording_) jets_.push_back(pathJet(*path_, projectNear(*path_, p, guess), higher_));
    return jets_[static_cast<std::size_t>(j - 1)];
  }
  /// Jet at arc length s (virtual vehicle).
  const PathJet& atArcLength(int j, double s) {
    if (j == 0) return initial_;
    if (recording_) jets_.push_back(pathJet(*path_, s, higher_));
    return jets_[static_cast<std::size_t>(j - 1)];
  }

 private:
  const Path* path_;
  bool higher_;
  bool recording_ = true;
  PathJet initial_;
  std::vector<PathJet> jets_;
  std::vector<std::optional<double>> offsets_;
  std::vector<double> omega_reference_;
};

/// θ_d − θ plus a multiple of 2π (a constant, so derivatives pass through). The multiple is
/// chosen on the first evaluation of a solve, wrapping that evaluation's error to (−π, π],
/// and then kept for the whole solve: wrapping every evaluation anew would make the objective
/// jump by (2π)²·q wherever a trial point's error crosses ±π, which a line search cannot
/// cross (it happens at every sharp turn of the curvature-led θ_d).
template <class T>
T orientationError(const T& theta_desired, const T& theta, std::optional<double>& offset) {
  const T diff = theta_desired - theta;
  if (!offset) {
    const double v = valueOfScalar(diff);
    offset = wrapAngle(v) - v;
  }
  return diff + *offset;
}

/// max(x, floor) on the value; the floored branch is a constant.
template <class T>
T floorValue(const T& x, double floor) {
  return valueOfScalar(x) < floor ? x * 0.0 + floor : x;
}

/// Robot-frame velocity (ẋ_m, ẏ_m) for motion at speed v along α_e against a tangent θ_P
/// (sin α_e = sigma, cos α_e = cos_alpha), at robot orientation θ: (3.22–3.23) rotated by −θ.
/// While dribbling, v is point E's speed and L·ω is removed from ẏ_m; (7.26–7.27).
template <class T>
void robotFrameVelocity(const T& theta_p, const T& theta, const T& sigma, const T& cos_alpha,
                        const T& omega, double speed, bool dribbling, double distance, T& vx,
                        T& vy) {
  using std::cos;
  using std::sin;
  const T phi = theta_p - theta;
  const T cp = cos(phi);
  const T sp = sin(phi);
  vx = speed * (cp * cos_alpha - sp * sigma);
  vy = speed * (sp * cos_alpha + cp * sigma);
  if (dribbling) vy = vy - distance * omega;
}

/// Evaluates J (5.52) and the constraints (5.53c–d) for inputs u (layout.variables() values).
/// g may be null; trace (only for T = double) receives the predicted trajectory. Returns
/// false when the point cannot be evaluated (a non-finite value).
template <class T>
bool evaluateShooting(const NmpcParams& p, const Layout& layout, const Eigen::Matrix3d& jm,
                      const Pose2& start, double start_s, ReferenceJets& refs, const T* u,
                      T& objective, T* g, NmpcPrediction* trace) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const bool op = p.formulation == NmpcFormulation::kOrthogonalProjection;
  const bool curvature_mode = p.orientation == OrientationMode::kCurvature;
  const double v = p.desired_speed;
  const double a_v2 = p.curvature_coefficient * v * v;
  const int n_u = layout.inputs;
  const int steps = layout.steps;
  const auto idx = [](int i) { return static_cast<std::size_t>(i); };

  // Every scalar carries a full derivative vector: Eigen's AutoDiffScalar mixes an empty
  // (constant) and a full one correctly only in some operations, so constants start from zero.
  const T zero = u[0] * 0.0;
  T x = zero + start.x;
  T y = zero + start.y;
  T theta = zero + start.theta;
  T s_virtual = zero + start_s;
  double guess = start_s;
  objective = zero;

  for (int j = 0; j <= steps; ++j) {
    // Reference point, errors and path quantities at time k + jτ.
    T heading;
    T curvature;
    T e[3];
    if (op) {
      T px = x;
      T py = y;
      if (p.dribbling) {
        px = px + p.dribble_distance * cos(theta);
        py = py + p.dribble_distance * sin(theta);
      }
      const PathJet& jet =
          refs.projection(j, Vec2(valueOfScalar(px), valueOfScalar(py)), guess);
      guess = jet.s;
      const LocalProjection<T> q = projectLocally(jet, px, py);
      heading = q.point.heading;
      curvature = q.point.curvature;
      e[0] = q.signed_distance;
      if (trace) trace->reference_s.push_back(jet.s);
    } else {
      const PathJet& jet = refs.atArcLength(j, valueOfScalar(s_virtual));
      const T ds = s_virtual - jet.s;
      const LocalPathPoint<T> q = evaluateJet(jet, ds);
      heading = q.heading;
      curvature = q.curvature;
      const T dx = x - q.x;
      const T dy = y - q.y;
      const T ct = cos(heading);
      const T st = sin(heading);
      e[0] = ct * dx + st * dy;   // x_e: along the tangent
      e[1] = -st * dx + ct * dy;  // y_e: left of it
      if (trace) trace->reference_s.push_back(valueOfScalar(s_virtual));
    }
    const T theta_d = curvature_mode ? T(heading + a_v2 * curvature)  // (4.29)/(7.23)
                                     : T(theta * 0.0 + p.constant_orientation);
    const int rot = op ? 1 : 2;
    e[rot] = orientationError(theta_d, theta, refs.wrapOffset(j));
    const int lat = op ? 0 : 1;

    if (trace) {
      trace->poses.push_back({valueOfScalar(x), valueOfScalar(y), valueOfScalar(theta)});
      Eigen::Vector3d ev = Eigen::Vector3d::Zero();
      for (int i = 0; i < n_u; ++i) ev[i] = valueOfScalar(e[i]);
      trace->errors.push_back(ev);
    }
    // (5.24)/(5.35) state part of the stage cost, j = 1..N in (5.52).
    if (j >= 1) {
      for (int i = 0; i < n_u; ++i) objective = objective + p.q[idx(i)] * e[i] * e[i];
    }
    if (j == steps) {
      // (5.25)/(5.36) terminal penalty.
      for (int i = 0; i < n_u; ++i) {
        objective = objective + 0.5 * p.terminal_weights[idx(i)] * e[i] * e[i];
      }
      // Terminal controller (5.26–5.27) / (5.37–5.39) and its constraints (5.31–5.32) /
      // (5.44–5.45).
      const double gain_lat = p.terminal_gains[idx(lat)];
      const double gain_rot = p.terminal_gains[idx(rot)];
      const T sigma = -gain_lat * e[lat] / v;
      if (g) g[layout.terminalLateral()] = sigma;
      const double sv = valueOfScalar(sigma);
      const T sigma_c = std::abs(sv) <= kMaxSinAlphaE
                            ? sigma
                            : T(sigma * 0.0 + std::copysign(kMaxSinAlphaE, sv));
      const T cos_alpha = sqrt(1.0 - sigma_c * sigma_c);
      const double omega_d = refs.omegaReference(steps);
      const T omega = omega_d + gain_rot * e[rot];
      T vx;
      T vy;
      robotFrameVelocity(heading, theta, sigma_c, cos_alpha, omega, v, p.dribbling,
                         p.dribble_distance, vx, vy);
      for (int i = 0; i < 3; ++i) {
        const T q = jm(i, 0) * vx + jm(i, 1) * vy + jm(i, 2) * omega;
        if (g) g[layout.terminalWheel(i)] = q;
        if (trace) trace->terminal_wheel_speeds[i] = valueOfScalar(q);
      }
      if (trace) {
        trace->terminal_command = {valueOfScalar(vx), valueOfScalar(vy), valueOfScalar(omega)};
        trace->terminal_sin_alpha = sv;
        trace->objective = valueOfScalar(objective);
      }
      break;
    }

    // Inputs of step j, held after the control horizon (5.53b).
    const T* uj = u + n_u * std::min(j, layout.control_steps - 1);
    for (int i = 0; i < n_u; ++i) objective = objective + p.r[idx(i)] * uj[i] * uj[i];
    const T sigma = uj[lat] / v;
    const T cos_alpha = sqrt(1.0 - sigma * sigma);
    T s_dot;
    if (op) {
      // (4.4) projection rate of the reference point (diagnostics only).
      s_dot = v * cos_alpha / floorValue(T(1.0 - curvature * e[0]), kMinProjectionDenominator);
    } else {
      s_dot = v * cos_alpha - uj[0];  // (5.34): u_e1 = −ṡ + v_R cos α_e
    }
    const double omega_d = refs.omegaReference(j);
    const T omega = omega_d - uj[rot];  // (5.34) / (5.23): u_rot = ω_d − ω
    T vx;
    T vy;
    robotFrameVelocity(heading, theta, sigma, cos_alpha, omega, v, p.dribbling,
                       p.dribble_distance, vx, vy);
    // (5.53c) wheel speeds of the step's command, (3.24) in the robot frame.
    Eigen::Vector3d wheels;
    for (int i = 0; i < 3; ++i) {
      const T q = jm(i, 0) * vx + jm(i, 1) * vy + jm(i, 2) * omega;
      if (g) g[3 * j + i] = q;
      wheels[i] = valueOfScalar(q);
    }
    if (trace) {
      trace->wheel_speeds.push_back(wheels);
      trace->commands.push_back({valueOfScalar(vx), valueOfScalar(vy), valueOfScalar(omega)});
      trace->s_dot.push_back(valueOfScalar(s_dot));
    }
    exactPoseStep(x, y, theta, vx, vy, omega, valueOfScalar(omega), p.tau);
    if (!op) s_virtual = s_virtual + s_dot * p.tau;
  }
  return std::isfinite(valueOfScalar(objective));
}

}  // namespace omni::core::nmpc_detail

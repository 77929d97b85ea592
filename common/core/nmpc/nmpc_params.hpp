#pragma once
// Parameters of the quasi-infinite-horizon NMPC path follower (thesis ch. 5.5, 7.4) and the
// stability conditions its terminal controllers impose on them (5.29–5.30, 5.41–5.43).

#include <array>

#include "core/control/path_follower.hpp"
#include "core/kinematics/three_wheel.hpp"

namespace omni::core {

/// Which error model the NMPC predicts and penalises (ch. 5.5.1).
enum class NmpcFormulation {
  kOrthogonalProjection,  ///< x_e = (y_e, θ_e), u_e = (v_R sin α_e, ω_d − ω); (5.22–5.23)
  kVirtualVehicle,        ///< x_e = (x_e, y_e, θ_e), u_e of (5.34); (5.33–5.34)
};

/// How Ipopt gets the Hessian of the Lagrangian.
enum class NmpcHessian {
  kExact,          ///< second-order forward differentiation of the shooting model
  kLimitedMemory,  ///< Ipopt's L-BFGS approximation (hessian_approximation limited-memory)
};

/// Largest |sin α_e| the optimiser may choose: v_R sin α_e is bounded to ±kMaxSinAlphaE·v_R so
/// that α_e = arcsin(·) keeps a finite derivative (|α_e| ≤ 81.9°).
inline constexpr double kMaxSinAlphaE = 0.99;
/// Largest horizon N = T_p/τ the controller accepts.
inline constexpr int kMaxHorizonSteps = 20;

/// Everything the NMPC is configured with. Weights and gains are indexed by the error
/// components of the formulation: orthogonal projection uses [0] = y_e and [1] = θ_e (the
/// third entry is ignored), Virtual Vehicle [0] = x_e, [1] = y_e, [2] = θ_e. The defaults are
/// the thesis' orthogonal-projection experiment (ch. 5.6); see the factories for the others.
struct NmpcParams {
  NmpcFormulation formulation = NmpcFormulation::kOrthogonalProjection;
  int horizon_steps = 3;      ///< N = T_p/τ, in [1, kMaxHorizonSteps]
  int control_steps = 3;      ///< N_c = T_c/τ, in [1, N]; inputs held after it (5.53b)
  double tau = 0.2;           ///< prediction sampling time τ [s], in (0, 1]
  std::array<double, 3> q{0.4, 1.0, 0.0};  ///< diag(Q) of (5.24)/(5.35), > 0 where used
  std::array<double, 3> r{0.2, 0.1, 0.0};  ///< diag(R) of (5.24)/(5.35), > 0 where used
  /// Terminal penalty E = ½ Σ p_i x_eT,i². The thesis' (5.25)/(5.36) is p = 1.
  std::array<double, 3> terminal_weights{1.0, 1.0, 1.0};
  /// Terminal controller gains: (α, β) of (5.26–5.27) or (κ, β, γ) of (5.37–5.39), ≥ 0.
  std::array<double, 3> terminal_gains{2.0, 2.0, 2.0};
  /// Reject parameters that violate (5.29–5.30) or (5.41–5.43) (the generalised form with p).
  bool check_terminal_conditions = true;
  double desired_speed = 1.0;  ///< v_R = v_d [m/s] (v_E while dribbling), in (0, 2.2]
  RobotGeometry geometry = RobotGeometry::fieldPlayer();  ///< L_w, δ and the limit q̇_m

  OrientationMode orientation = OrientationMode::kConstant;
  double constant_orientation = 0.0;  ///< θ_d [rad] with OrientationMode::kConstant
  /// a in θ_d = θ_P + a·c·v_d² with OrientationMode::kCurvature: 0.9 in fig. 5.5, 0.5 in
  /// fig. 5.7, 0.2 while dribbling (ch. 7.4).
  double curvature_coefficient = 0.9;

  /// Dribbling (ch. 7.4): point E = R + L(cos θ, sin θ) follows the path instead of R.
  bool dribbling = false;
  double dribble_distance = 0.2;  ///< L [m] of point E, > 0 when dribbling

  double delay = 0.25;  ///< τ^c [s] of the delay compensation (ch. 5.5.3), in [0, 1]

  // Solver.
  NmpcHessian hessian = NmpcHessian::kExact;
  bool warm_start = true;       ///< start from the shifted previous solution
  /// CPU-time cap of one solve [s], > 0, below the 20 ms cycle: Ipopt's max_cpu_time and the
  /// thread's CPU clock checked at every Ipopt iteration.
  double max_cpu_time = 0.015;
  int max_iterations = 50;      ///< Ipopt's max_iter, ≥ 0 (0 makes every solve fail)
  double tolerance = 1e-4;      ///< Ipopt's tol, > 0
  double mu_init = 1e-3;        ///< Ipopt's mu_init, > 0 (monotone barrier strategy)

  /// Number of error components (2 or 3) and of inputs per step (same).
  int dimension() const {
    return formulation == NmpcFormulation::kOrthogonalProjection ? 2 : 3;
  }

  /// Thesis ch. 5.6, orthogonal projection: Q = diag(0.4, 1.0), R = diag(0.2, 0.1),
  /// α = β = 2, T_p = T_c = 3τ, τ = 0.2 s, τ^c = 0.25 s, v_d = 1 m/s.
  static NmpcParams thesisOrthogonalProjection();
  /// Thesis ch. 5.6, Virtual Vehicle: Q = diag(1.2, 1.4, 1.4), R = diag(0.08, 0.1, 0.1),
  /// κ = β = γ = 2, T_p = T_c = 3τ, τ = 0.2 s, τ^c = 0.25 s, v_d = 1 m/s, a = 0.5 (fig. 5.7).
  static NmpcParams thesisVirtualVehicle();
  /// Thesis ch. 7.4, dribbling: orthogonal projection of point E at distance L, Q = diag(0.3,
  /// 0.5), R = diag(0.2, 0.1), α = β = 2, θ_d = θ_P + 0.2·c·v_E², v_E = 0.8 m/s (eight path).
  static NmpcParams thesisDribbling(double dribble_distance);
};

/// One terminal-controller condition k·p − q − r·k² ≥ 0; (5.29–5.30) and (5.41–5.43) with
/// p = 1, generalised to E = ½ p x². It makes Ė + F ≤ 0 for that error component (5.11).
bool terminalConditionHolds(double gain, double q, double r, double terminal_weight);

/// Which component (0-based, in the formulation's order) violates its terminal condition, or
/// −1 when all hold.
int violatedTerminalCondition(const NmpcParams& params);

/// Throws std::invalid_argument naming the first parameter out of range (see NmpcParams), and,
/// with check_terminal_conditions, the component whose condition fails.
void validate(const NmpcParams& params);

}  // namespace omni::core

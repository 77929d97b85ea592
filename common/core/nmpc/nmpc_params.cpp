#include "core/nmpc/nmpc_params.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::core {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("NmpcParams: " + what);
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

NmpcParams NmpcParams::thesisOrthogonalProjection() { return NmpcParams{}; }

NmpcParams NmpcParams::thesisVirtualVehicle() {
  NmpcParams p;
  p.formulation = NmpcFormulation::kVirtualVehicle;
  p.q = {1.2, 1.4, 1.4};
  p.r = {0.08, 0.1, 0.1};
  p.terminal_gains = {2.0, 2.0, 2.0};
  p.curvature_coefficient = 0.5;
  return p;
}

NmpcParams NmpcParams::thesisDribbling(double dribble_distance) {
  NmpcParams p;
  p.q = {0.3, 0.5, 0.0};
  p.r = {0.2, 0.1, 0.0};
  p.desired_speed = 0.8;
  p.orientation = OrientationMode::kCurvature;
  p.curvature_coefficient = 0.2;  // the ch. 7.4 k_θ (kThesisDribbleOrientationGain)
  p.dribbling = true;
  p.dribble_distance = dribble_distance;
  return p;
}

// (5.29–5.30), (5.41–5.43) terminal-controller stability conditions
bool terminalConditionHolds(double gain, double q, double r, double terminal_weight) {
  return gain * terminal_weight - q - r * gain * gain >= 0.0;
}

int violatedTerminalCondition(const NmpcParams& p) {
  for (int i = 0; i < p.dimension(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!terminalConditionHolds(p.terminal_gains[k], p.q[k], p.r[k], p.terminal_weights[k])) {
      return i;
    }
  }
  return -1;
}

void validate(const NmpcParams& p) {
  require(p.horizon_steps >= 1 && p.horizon_steps <= kMaxHorizonSteps,
          "horizon_steps must be in [1, " + std::to_string(kMaxHorizonSteps) + "]");
  require(p.control_steps >= 1 && p.control_steps <= p.horizon_steps,
          "control_steps must be in [1, horizon_steps]");
  require(finite(p.tau) && p.tau > 0.0 && p.tau <= 1.0, "tau must be in (0, 1] s");
  for (int i = 0; i < p.dimension(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::string idx = "[" + std::to_string(i) + "]";
    require(finite(p.q[k]) && p.q[k] > 0.0, "q" + idx + " must be finite and > 0");
    require(finite(p.r[k]) && p.r[k] > 0.0, "r" + idx + " must be finite and > 0");
    require(finite(p.terminal_weights[k]) && p.terminal_weights[k] > 0.0,
            "terminal_weights" + idx + " must be finite and > 0");
    require(finite(p.terminal_gains[k]) && p.terminal_gains[k] >= 0.0,
            "terminal_gains" + idx + " must be finite and >= 0");
  }
  require(finite(p.desired_speed) && p.desired_speed > 0.0 && p.desired_speed <= 2.2,
          "desired_speed must be in (0, 2.2] m/s");
  require(finite(p.constant_orientation), "constant_orientation must be finite");
  require(finite(p.curvature_coefficient), "curvature_coefficient must be finite");
  require(!p.dribbling || p.formulation == NmpcFormulation::kOrthogonalProjection,
          "dribbling uses the orthogonal-projection formulation (ch. 7.4)");
  require(!p.dribbling || (finite(p.dribble_distance) && p.dribble_distance > 0.0 &&
                           p.dribble_distance <= 1.0),
          "dribble_distance must be in (0, 1] m");
  require(finite(p.delay) && p.delay >= 0.0 && p.delay <= 1.0, "delay must be in [0, 1] s");
  require(finite(p.max_cpu_time) && p.max_cpu_time > 0.0, "max_cpu_time must be > 0 s");
  require(p.max_iterations >= 0, "max_iterations must be >= 0");
  require(finite(p.tolerance) && p.tolerance > 0.0, "tolerance must be > 0");
  require(finite(p.mu_init) && p.mu_init > 0.0, "mu_init must be > 0");
  if (p.check_terminal_conditions) {
    const int bad = violatedTerminalCondition(p);
    require(bad < 0, "terminal_gains[" + std::to_string(bad) +
                         "] violates k*p - q - r*k^2 >= 0 ((5.29-5.30) / (5.41-5.43))");
  }
}

}  // namespace omni::core

#pragma once
// Exact discretization of the robot's kinematic model (3.2) for a robot-frame velocity
// (ẋ_m, ẏ_m, ω) held over one prediction step τ (thesis ch. 5.5.2, (5.46–5.50)).
//
// (5.47–5.48) divide by ω and (5.49–5.50) hold for ω = 0 only. Both are one formula:
//   sin(θ+z) − sin θ = ω·τ·(cos θ·S(z) − sin θ·C(z)),  cos(θ+z) − cos θ = −ω·τ·(cos θ·C(z) + sin θ·S(z))
// with z = ωτ, S(z) = sin z / z and C(z) = (1 − cos z)/z, which are smooth through z = 0
// (S(0) = 1, C(0) = 0 gives (5.49–5.50) exactly). So the step and its derivatives are
// continuous in ω, which the optimiser needs; near z = 0 S and C come from their series.
// Templated on the scalar so the NMPC differentiates it; the double overload is for callers.

#include <cmath>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"

namespace omni::core {

/// Below this |ωτ| the rotation integrals S and C are evaluated by their Taylor series (the
/// truncation error there is below 1e-17).
inline constexpr double kSeriesThreshold = 1e-2;

/// S(z) = sin z / z and C(z) = (1 − cos z)/z, smooth through z = 0; zvalue is z's value.
template <class T>
void rotationIntegrals(const T& z, double zvalue, T& s, T& c) {
  using std::cos;
  using std::sin;
  if (std::abs(zvalue) < kSeriesThreshold) {
    const T z2 = z * z;
    s = 1.0 - z2 * (1.0 / 6.0 - z2 * (1.0 / 120.0));
    c = z * (0.5 - z2 * (1.0 / 24.0 - z2 * (1.0 / 720.0)));
  } else {
    s = sin(z) / z;
    c = (1.0 - cos(z)) / z;
  }
}

/// Pose after one step τ with robot-frame velocity (vx, vy, ω) held; (5.46–5.50).
/// omega_value is ω's numerical value (selects the series branch).
template <class T>
void exactPoseStep(T& x, T& y, T& theta, const T& vx, const T& vy, const T& omega,
                   double omega_value, double tau) {
  using std::cos;
  using std::sin;
  T s;
  T c;
  const T z = omega * tau;
  rotationIntegrals(z, omega_value * tau, s, c);
  const T ct = cos(theta);
  const T st = sin(theta);
  // Robot-frame displacement τ·[[S, −C], [C, S]]·(vx, vy), rotated into the world by θ.
  const T dx_m = tau * (s * vx - c * vy);
  const T dy_m = tau * (c * vx + s * vy);
  x = x + ct * dx_m - st * dy_m;   // (5.47) / (5.49)
  y = y + st * dx_m + ct * dy_m;   // (5.48) / (5.50)
  theta = theta + omega * tau;     // (5.46)
}

/// (5.46–5.50) for a pose: the robot-frame velocity (ẋ_m, ẏ_m, ω) held over tau ≥ 0 [s]. The
/// orientation of the result is not wrapped.
Pose2 exactPoseStep(const Pose2& pose, const Eigen::Vector3d& robot_velocity, double tau);

}  // namespace omni::core

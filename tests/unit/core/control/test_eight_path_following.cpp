// Both translation controllers on the ch. 4.4 eight (4.27–4.28), x = 1.8 sin 2p, y = 1.2 sin p,
// at v_d = 1 m/s over the linearized model (3.5). The eight's tips are turns of radius 0.1 m
// (c = 10 1/m), far beyond what either Lyapunov argument covers globally:
//  - orthogonal projection: V decreases while the robot stays in the tube 1 − c·x_n > 0, where
//    the projection is smooth and ẋ_n = v sin α_e (4.5) holds; the starts are chosen (at the
//    top of the upper lobe, c ≈ 0.09) so that the robot has converged before the first tip,
//    and the test asserts the tube condition at every step before relying on it;
//  - Virtual Vehicle: V̇ ≤ 0 wherever (4.23)'s denominator is not floored. At the tips D
//    would cross 0 already for |y_e| ≈ 3 cm, so the test asserts that the floor is never
//    needed from these starts (the robot has converged before the first tip) and then that V
//    never increases.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "closed_loop.hpp"
#include "core/control/orthogonal_projection.hpp"
#include "core/control/virtual_vehicle.hpp"
#include "core/paths/eight_path.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLyapunovSlack = 1e-9;
constexpr double kDt = 2e-3;
constexpr double kDuration = 18.0;  // more than one lap of the 15.7 m eight
constexpr double kSettled = 4.0;    // [s] after which the robot must stay on the path

using State2 = Eigen::Matrix<double, 2, 1>;
using State3 = Eigen::Matrix<double, 3, 1>;

// Starts: signed distance from the top of the upper lobe, positive left (inside the lobe).
const std::vector<double> kOffsets = {0.0, 0.5, -0.5, -1.5};

std::shared_ptr<const EightPath> eight() {
  return std::make_shared<EightPath>(EightPath::pathFollowing());
}

Vec2 startAt(const EightPath& path, double offset) {
  const PathPoint top = path.at(path.arcLengthAt(kPi / 2));
  return top.position + offset * unitVector(top.heading + kPi / 2);
}

TEST(EightPathFollowing, TheTestStartsAreWhereTheyAreMeant) {
  const auto path = eight();
  const PathPoint top = path->at(path->arcLengthAt(kPi / 2));
  EXPECT_NEAR(top.position.x(), 0.0, 1e-9);
  EXPECT_NEAR(top.position.y(), 1.2, 1e-9);
  EXPECT_NEAR(std::abs(top.heading), kPi, 1e-9);
  EXPECT_LT(std::abs(top.curvature), 0.1);
  for (double offset : kOffsets) {
    const auto q = path->project(startAt(*path, offset));
    EXPECT_NEAR(q.signed_distance, offset, 1e-6);
  }
}

TEST(EightPathFollowing, OrthogonalProjectionConvergesAndStaysOnThePath) {
  const auto path = eight();
  const test::EightCurve curve;
  const OrthogonalProjectionController ctrl;
  for (double offset : kOffsets) {
    SCOPED_TRACE(offset);
    State2 x = startAt(*path, offset);
    std::optional<double> hint;
    double previous_v = INFINITY, previous_s = 0.0, previous_s_dot = 0.0, travelled = 0.0;
    double worst_settled = 0.0;
    const int steps = static_cast<int>(kDuration / kDt);
    for (int i = 0; i <= steps; ++i) {
      const auto out = ctrl.compute(x, *path, hint);
      ASSERT_GT(1.0 - out.curvature * out.x_n, 0.0) << "left the tube at step " << i;
      ASSERT_LE(out.lyapunov, previous_v + kLyapunovSlack) << "V increased at step " << i;
      if (hint) {
        // No branch jump, also where the eight crosses itself: Q moves by ≈ ṡ·dt.
        double ds = out.s - previous_s;
        ds -= path->length() * std::round(ds / path->length());
        ASSERT_NEAR(ds, 0.5 * (out.s_dot + previous_s_dot) * kDt, 2e-4) << "step " << i;
        travelled += ds;
      }
      if (i * kDt >= kSettled && i % 25 == 0) {
        const double p = curve.closestParameter(x);
        worst_settled = std::max(worst_settled, (curve.at(p) - x).norm());
        const Vec2 t = curve.tangent(p);
        ASSERT_LT(std::abs(angleDiff(out.alpha, std::atan2(t.y(), t.x()))), 0.01);
      }
      previous_v = out.lyapunov;
      previous_s = out.s;
      previous_s_dot = out.s_dot;
      hint = out.s;
      const std::function<State2(const State2&)> f = [&](const State2& p) -> State2 {
        return ctrl.compute(p, *path, out.s).u();
      };
      x = test::rk4Step<2>(f, x, kDt);
    }
    EXPECT_LT(worst_settled, 0.01);
    EXPECT_GT(travelled, path->length());  // a full lap: both tips and the crossing twice
  }
}

TEST(EightPathFollowing, VirtualVehicleConvergesAndStaysOnThePath) {
  const auto path = eight();
  const test::EightCurve curve;
  for (double offset : kOffsets) {
    SCOPED_TRACE(offset);
    const VirtualVehicleController ctrl(path, startAt(*path, offset));
    State3 x(0, 0, ctrl.arcLength());
    x.head<2>() = startAt(*path, offset);
    const std::function<State3(const State3&)> f = [&](const State3& z) -> State3 {
      const auto o = ctrl.evaluateAt(z.head<2>(), z(2));
      return State3(o.u1, o.u2, o.s_dot);
    };
    double previous_v = INFINITY, travelled = 0.0, worst_settled = 0.0;
    const int steps = static_cast<int>(kDuration / kDt);
    for (int i = 0; i <= steps; ++i) {
      const auto out = ctrl.evaluateAt(x.head<2>(), x(2));
      // From these starts the robot is close enough to the path before each tip that the
      // floor is never needed, so the Lyapunov argument covers the whole run.
      ASSERT_FALSE(out.denominator_limited) << "step " << i;
      ASSERT_LE(out.lyapunov, previous_v + kLyapunovSlack) << "V increased at step " << i;
      if (i * kDt >= kSettled && i % 25 == 0) {
        const double p = curve.closestParameter(x.head<2>());
        worst_settled = std::max(worst_settled, (curve.at(p) - x.head<2>()).norm());
        ASSERT_LT((x.head<2>() - path->at(out.s).position).norm(), 0.01) << "step " << i;
        ASSERT_LT(std::abs(out.alpha_e), 0.01);
      }
      previous_v = out.lyapunov;
      const State3 next = test::rk4Step<3>(f, x, kDt);
      travelled += next(2) - x(2);
      x = next;
    }
    EXPECT_LT(worst_settled, 0.01);
    EXPECT_GT(travelled, path->length());
  }
}

}  // namespace
}  // namespace omni::core

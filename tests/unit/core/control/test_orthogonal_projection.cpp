#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "closed_loop.hpp"
#include "core/control/orthogonal_projection.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLyapunovSlack = 1e-9;

using State2 = Eigen::Matrix<double, 2, 1>;

// One closed-loop run of the orthogonal-projection controller on the linearized model (3.5):
// ẋ = u1, ẏ = u2, integrated with RK4; the projection hint is the previous step's s.
struct Trajectory {
  std::vector<double> time;
  std::vector<Vec2> position;
  std::vector<OrthogonalProjectionOutput> output;
};

Trajectory simulate(const OrthogonalProjectionController& ctrl, const Path& path, const Vec2& start,
                    double duration, double dt = 1e-3) {
  Trajectory run;
  State2 x = start;
  std::optional<double> hint;
  const int steps = static_cast<int>(std::round(duration / dt));
  for (int i = 0; i <= steps; ++i) {
    const OrthogonalProjectionOutput out = ctrl.compute(x, path, hint);
    run.time.push_back(i * dt);
    run.position.push_back(x);
    run.output.push_back(out);
    const std::function<State2(const State2&)> f = [&](const State2& p) -> State2 {
      return ctrl.compute(p, path, out.s).u();
    };
    x = test::rk4Step<2>(f, x, dt);
    hint = out.s;
  }
  return run;
}

void expectLyapunovNonIncreasing(const Trajectory& run) {
  for (std::size_t i = 1; i < run.output.size(); ++i) {
    ASSERT_LE(run.output[i].lyapunov, run.output[i - 1].lyapunov + kLyapunovSlack)
        << "V increased at t = " << run.time[i];
  }
}

TEST(OrthogonalProjection, RejectsInvalidParameters) {
  EXPECT_THROW(OrthogonalProjectionController({.gain = 0.0}), std::invalid_argument);
  EXPECT_THROW(OrthogonalProjectionController({.gain = -1.0}), std::invalid_argument);
  EXPECT_THROW(OrthogonalProjectionController({.gain = NAN}), std::invalid_argument);
  EXPECT_THROW(OrthogonalProjectionController({.desired_speed = -0.1}), std::invalid_argument);
  EXPECT_THROW(OrthogonalProjectionController({.desired_speed = INFINITY}), std::invalid_argument);
  EXPECT_THROW(OrthogonalProjectionController({.lyapunov_kd = 0.0}), std::invalid_argument);
  EXPECT_THROW(OrthogonalProjectionController({.lyapunov_ktheta = -2.0}), std::invalid_argument);
  EXPECT_NO_THROW(OrthogonalProjectionController({.desired_speed = 0.0}));
}

TEST(OrthogonalProjection, DefaultsAreTheChapter44Experiment) {
  const OrthogonalProjectionController ctrl;
  EXPECT_DOUBLE_EQ(ctrl.params().gain, 2.5);
  EXPECT_DOUBLE_EQ(ctrl.params().desired_speed, 1.0);
}

TEST(OrthogonalProjection, CommandGeometryOnALine) {
  // Path along +x; the robot 0.4 m to the left must move forward at v_d and towards the path
  // along the exponential curve x_n = x_n0·exp(−k x_t), whose slope there is −k·x_n.
  const LinePath line({0.0, 0.0}, {10.0, 0.0});
  const OrthogonalProjectionController ctrl({.gain = 2.5, .desired_speed = 1.3});
  const auto left = ctrl.compute({3.0, 0.4}, line);
  EXPECT_NEAR(left.u().norm(), 1.3, 1e-12);
  EXPECT_GT(left.u1, 0.0);
  EXPECT_LT(left.u2, 0.0);
  EXPECT_NEAR(left.u2 / left.u1, -2.5 * 0.4, 1e-12);
  EXPECT_NEAR(left.x_n, 0.4, 1e-12);
  EXPECT_NEAR(left.s, 3.0, 1e-12);
  // Mirror symmetry about the path.
  const auto right = ctrl.compute({3.0, -0.4}, line);
  EXPECT_NEAR(right.u1, left.u1, 1e-12);
  EXPECT_NEAR(right.u2, -left.u2, 1e-12);
  // On the path: along the tangent. Far away: almost straight at the path.
  const auto on = ctrl.compute({3.0, 0.0}, line);
  EXPECT_NEAR(on.u1, 1.3, 1e-12);
  EXPECT_NEAR(on.u2, 0.0, 1e-12);
  const auto far = ctrl.compute({3.0, 1e4}, line);
  EXPECT_NEAR(far.alpha_e, -kPi / 2, 1e-4);
  EXPECT_GT(far.lyapunov, left.lyapunov);
  EXPECT_DOUBLE_EQ(on.lyapunov, 0.0);
}

TEST(OrthogonalProjection, ProjectionRateOnACircle) {
  // A robot moving along the tangent at distance x_n from a circle of curvature c sweeps
  // the projection at v/(1 − c x_n): slower outside, faster inside (angular rate v/(r − x_n)).
  const double r = 2.0;
  EXPECT_NEAR(projectionRate(1.0, 0.0, 1.0 / r, -0.5), 1.0 * r / (r + 0.5), 1e-12);
  EXPECT_NEAR(projectionRate(1.0, 0.0, 1.0 / r, 0.5), 1.0 * r / (r - 0.5), 1e-12);
  // At the centre of curvature the rate stays finite.
  EXPECT_TRUE(std::isfinite(projectionRate(1.0, 0.0, 1.0 / r, r)));
  EXPECT_TRUE(std::isfinite(projectionRate(1.0, 0.0, 1.0 / r, 5 * r)));
}

// Starts of every closed-loop test: on the path, 0.5 m to either side, 1.5 m off.
const std::vector<double> kOffsets = {0.0, 0.5, -0.5, 1.5, -1.5};

TEST(OrthogonalProjection, ClosedLoopOnALineFollowsTheExactApproachCurve) {
  const Vec2 a(-2.0, 1.0), b(60.0, 20.0);
  const Vec2 d = (b - a).normalized(), n(-d.y(), d.x());
  const LinePath line(a, b);
  const OrthogonalProjectionController ctrl;  // k = 2.5, v_d = 1
  for (double offset : kOffsets) {
    SCOPED_TRACE(offset);
    const Trajectory run = simulate(ctrl, line, a + 2.0 * d + offset * n, 6.0);
    expectLyapunovNonIncreasing(run);
    double previous = std::abs(offset);
    for (std::size_t i = 0; i < run.position.size(); ++i) {
      const double dist = test::signedLineDistance(run.position[i], a, d);
      ASSERT_LE(std::abs(dist), previous + 1e-12) << "distance grew at t = " << run.time[i];
      previous = std::abs(dist);
      // The distance never changes side: the approach is monotone, without overshoot.
      ASSERT_GE(dist * offset, 0.0);
      // ẋ_n = v_d sin(arctan(−k x_n)) solved exactly.
      if (i % 250 == 0) {
        ASSERT_NEAR(std::abs(dist),
                    test::exactApproachDistance(std::abs(offset), 2.5, 1.0, run.time[i]), 1e-7)
            << "t = " << run.time[i];
      }
    }
    const Vec2 u = run.output.back().u();
    EXPECT_LT(std::abs(test::signedLineDistance(run.position.back(), a, d)), 0.01);
    EXPECT_LT(std::abs(angleDiff(std::atan2(u.y(), u.x()), std::atan2(d.y(), d.x()))), 0.01);
    EXPECT_NEAR(u.norm(), 1.0, 1e-12);
  }
}

TEST(OrthogonalProjection, ClosedLoopOnCirclesBothDirections) {
  // ẋ_n = v_R sin α_e (4.5) holds on any path while 1 − c x_n > 0, so the distance follows the
  // same exact curve as on a line. 1.5 m off is tested on the outside only: the inside start
  // would lie beyond the centre, where the projection is not defined continuously.
  const Vec2 centre(1.0, -0.5);
  const double r = 1.2;
  for (bool ccw : {true, false}) {
    const CirclePath circle(centre, r, ccw, 0.3);
    const OrthogonalProjectionController ctrl;
    const double outward = ccw ? -1.0 : 1.0;  // sign of x_n outside the circle (left = +)
    for (double offset : {0.0, 0.5, -0.5, 1.5 * outward}) {
      SCOPED_TRACE(testing::Message() << "ccw " << ccw << " offset " << offset);
      const double phi0 = 0.7;
      // Radial position with signed distance `offset` (positive left of the tangent).
      const double radius = r - (ccw ? offset : -offset);
      const Trajectory run = simulate(ctrl, circle, centre + radius * unitVector(phi0), 6.0);
      expectLyapunovNonIncreasing(run);
      for (std::size_t i = 0; i < run.position.size(); ++i) {
        ASSERT_GT(1.0 - run.output[i].curvature * run.output[i].x_n, 0.0);
        if (i % 250 == 0) {
          const double dist = std::abs((run.position[i] - centre).norm() - r);
          ASSERT_NEAR(dist, test::exactApproachDistance(std::abs(offset), 2.5, 1.0, run.time[i]),
                      1e-6)
              << "t = " << run.time[i];
        }
      }
      const Vec2 p = run.position.back() - centre;
      const double tangent = std::atan2(p.y(), p.x()) + (ccw ? kPi / 2 : -kPi / 2);
      const Vec2 u = run.output.back().u();
      EXPECT_LT(std::abs(p.norm() - r), 0.01);
      EXPECT_LT(std::abs(angleDiff(std::atan2(u.y(), u.x()), tangent)), 0.01);
    }
  }
}

TEST(OrthogonalProjection, ZeroSpeedHoldsStill) {
  const LinePath line({0.0, 0.0}, {5.0, 0.0});
  const OrthogonalProjectionController ctrl({.desired_speed = 0.0});
  const auto out = ctrl.compute({1.0, 0.7}, line);
  EXPECT_DOUBLE_EQ(out.u1, 0.0);
  EXPECT_DOUBLE_EQ(out.u2, 0.0);
  EXPECT_TRUE(std::isfinite(out.alpha));
}

TEST(OrthogonalProjection, FlagsTheCentreOfCurvature) {
  const CirclePath circle({0.0, 0.0}, 1.0);
  const OrthogonalProjectionController ctrl;
  EXPECT_FALSE(ctrl.compute({0.5, 0.0}, circle).near_singularity);
  const auto centre = ctrl.compute({0.0, 0.0}, circle, 0.4);
  EXPECT_TRUE(centre.near_singularity);
  EXPECT_TRUE(std::isfinite(centre.s_dot));
  EXPECT_TRUE(std::isfinite(centre.u1) && std::isfinite(centre.u2));
}

}  // namespace
}  // namespace omni::core

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "closed_loop.hpp"
#include "core/control/translation_input.hpp"
#include "core/control/virtual_vehicle.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLyapunovSlack = 1e-9;

using State3 = Eigen::Matrix<double, 3, 1>;  // robot x, y and the virtual vehicle's s

// Closed loop of the robot (3.5) and the virtual vehicle, (x, y, s) integrated together with
// RK4 through the controller's pure evaluateAt().
struct Trajectory {
  std::vector<double> time;
  std::vector<Vec2> position;
  std::vector<VirtualVehicleOutput> output;
};

Trajectory simulate(const VirtualVehicleController& ctrl, const Vec2& start, double duration,
                    double dt = 1e-3) {
  Trajectory run;
  State3 x(start.x(), start.y(), ctrl.arcLength());
  const std::function<State3(const State3&)> f = [&](const State3& z) -> State3 {
    const VirtualVehicleOutput o = ctrl.evaluateAt(z.head<2>(), z(2));
    return State3(o.u1, o.u2, o.s_dot);
  };
  const int steps = static_cast<int>(std::round(duration / dt));
  for (int i = 0; i <= steps; ++i) {
    run.time.push_back(i * dt);
    run.position.push_back(x.head<2>());
    run.output.push_back(ctrl.evaluateAt(x.head<2>(), x(2)));
    x = test::rk4Step<3>(f, x, dt);
  }
  return run;
}

void expectLyapunovNonIncreasing(const Trajectory& run) {
  for (std::size_t i = 1; i < run.output.size(); ++i) {
    ASSERT_FALSE(run.output[i].denominator_limited) << "t = " << run.time[i];
    ASSERT_LE(run.output[i].lyapunov, run.output[i - 1].lyapunov + kLyapunovSlack)
        << "V increased at t = " << run.time[i];
  }
}

std::shared_ptr<const Path> line(const Vec2& a, const Vec2& b) {
  return std::make_shared<LinePath>(a, b);
}

TEST(VirtualVehicle, RejectsInvalidParameters) {
  const auto path = line({0, 0}, {1, 0});
  const Vec2 p(0, 0);
  EXPECT_THROW(VirtualVehicleController(nullptr, p), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.k1 = 0.0}), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.k2 = -1.0}), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.kp = NAN}), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.ktheta = 0.0}), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.desired_speed = -1.0}), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.min_denominator = 0.0}), std::invalid_argument);
  EXPECT_THROW(VirtualVehicleController(path, p, {.min_denominator = 1.5}), std::invalid_argument);
  VirtualVehicleController ok(path, p);
  EXPECT_THROW(ok.step(p, -0.01), std::invalid_argument);
  EXPECT_THROW(ok.step(p, NAN), std::invalid_argument);
  EXPECT_THROW(ok.reset(nullptr, p), std::invalid_argument);
}

TEST(VirtualVehicle, DefaultsAreTheChapter44Experiment) {
  const VirtualVehicleController ctrl(line({0, 0}, {1, 0}), {0, 0});
  EXPECT_DOUBLE_EQ(ctrl.params().k1, 2.5);
  EXPECT_DOUBLE_EQ(ctrl.params().k2, 2.5);
  EXPECT_DOUBLE_EQ(ctrl.params().kp, 2.0);
  EXPECT_DOUBLE_EQ(ctrl.params().ktheta, 1.0);
  EXPECT_DOUBLE_EQ(ctrl.params().desired_speed, 1.0);
}

TEST(VirtualVehicle, StartsAtTheProjectionOfTheStart) {
  const auto circle = std::make_shared<CirclePath>(Vec2(1.0, 2.0), 1.5, true, 0.4);
  const Vec2 start = Vec2(1.0, 2.0) + 2.3 * unitVector(1.9);
  const VirtualVehicleController ctrl(circle, start);
  const auto out = ctrl.evaluate(start);
  EXPECT_NEAR(out.x_e, 0.0, 1e-9);
  EXPECT_NEAR(out.y_e, -0.8, 1e-9);  // outside a counter-clockwise circle is right
  EXPECT_NEAR(out.s, (1.9 - 0.4) * 1.5, 1e-9);
}

TEST(VirtualVehicle, ErrorsAreInThePathFrame) {
  // Path along +y: the tangent is world +y, the left normal world −x.
  const auto path = line({0, 0}, {0, 10});
  VirtualVehicleController ctrl(path, {0, 0});
  ctrl.setArcLength(4.0);
  const auto out = ctrl.evaluate({-0.3, 4.5});
  EXPECT_NEAR(out.x_e, 0.5, 1e-12);
  EXPECT_NEAR(out.y_e, 0.3, 1e-12);
  EXPECT_NEAR(out.theta_p, kPi / 2, 1e-12);
  // Robot left of the path: it must move towards the path (+x in the world) and forward.
  EXPECT_GT(out.u1, 0.0);
  EXPECT_GT(out.u2, 0.0);
  EXPECT_NEAR(out.u().norm(), 1.0, 1e-12);
}

TEST(VirtualVehicle, StepAdvancesByTheRateTimesDt) {
  const auto circle = std::make_shared<CirclePath>(Vec2(0, 0), 1.0);
  VirtualVehicleController ctrl(circle, {1.2, 0.1});
  const double s0 = ctrl.arcLength();
  const auto out = ctrl.step({1.2, 0.1}, 0.02);
  EXPECT_DOUBLE_EQ(out.s, s0);
  EXPECT_NEAR(ctrl.arcLength(), s0 + out.s_dot * 0.02, 1e-12);
  // A closed path wraps s.
  ctrl.setArcLength(circle->length() - 0.001);
  ctrl.step(circle->at(circle->length() - 0.001).position, 0.02);
  EXPECT_NEAR(ctrl.arcLength(), 0.02 - 0.001, 1e-9);
  // An open path clamps s at its end.
  const auto seg = line({0, 0}, {1, 0});
  VirtualVehicleController open(seg, {0.999, 0.0});
  open.step({0.999, 0.0}, 0.5);
  EXPECT_DOUBLE_EQ(open.arcLength(), 1.0);
  // dt = 0 leaves s where it is.
  const double before = open.arcLength();
  open.step({0.3, 0.2}, 0.0);
  EXPECT_DOUBLE_EQ(open.arcLength(), before);
}

TEST(VirtualVehicle, OnALineTheErrorsDecayAsDerived) {
  // On a line (c = 0) the error kinematics give ẋ_e = −ṡ + v cos α_e = −k2·x_e, so
  // x_e = x_e0·e^{−k2 t}, and ẏ_e = v sin(arctan(−k1 y_e)), the exponential approach.
  const Vec2 a(1.0, -3.0), b(40.0, 25.0);
  const Vec2 d = (b - a).normalized(), n(-d.y(), d.x());
  const auto path = line(a, b);
  for (double lateral : {0.0, 0.5, -0.5, 1.5, -1.5}) {
    for (double along : {0.0, 0.8, -0.8}) {
      SCOPED_TRACE(testing::Message() << "lateral " << lateral << " along " << along);
      const Vec2 start = a + 3.0 * d + lateral * n;
      VirtualVehicleController ctrl(path, start);
      ctrl.setArcLength(3.0 - along);  // the robot is `along` ahead of the virtual vehicle
      const Trajectory run = simulate(ctrl, start, 6.0);
      expectLyapunovNonIncreasing(run);
      for (std::size_t i = 0; i < run.time.size(); i += 200) {
        const Vec2 rel = run.position[i] - path->at(run.output[i].s).position;
        const double t = run.time[i];
        ASSERT_NEAR(rel.dot(d), along * std::exp(-2.5 * t), 1e-7) << "t = " << t;
        ASSERT_NEAR(std::abs(rel.dot(n)),
                    test::exactApproachDistance(std::abs(lateral), 2.5, 1.0, t), 1e-7)
            << "t = " << t;
      }
      const auto& last = run.output.back();
      EXPECT_LT((run.position.back() - path->at(last.s).position).norm(), 0.01);
      EXPECT_LT(std::abs(angleDiff(std::atan2(last.u2, last.u1), std::atan2(d.y(), d.x()))), 0.01);
      // Once converged the virtual vehicle moves at the robot's speed.
      EXPECT_NEAR(last.s_dot, 1.0, 0.01);
    }
  }
}

TEST(VirtualVehicle, ClosedLoopOnCirclesBothDirections) {
  // c = 1/1.2 and 1/0.6 are below maxGuaranteedCurvature() (≈ 1.75 for the defaults), so V
  // must never increase from any start.
  const Vec2 centre(-1.0, 0.5);
  for (double r : {1.2, 0.6}) {
    for (bool ccw : {true, false}) {
      const auto circle = std::make_shared<CirclePath>(centre, r, ccw, -0.4);
      const double outward = ccw ? -1.0 : 1.0;
      for (double offset : {0.0, 0.5, -0.5, 1.5 * outward}) {
        for (double behind : {0.0, 0.6, -0.6}) {
          SCOPED_TRACE(testing::Message() << "r " << r << " ccw " << ccw << " offset " << offset
                                          << " behind " << behind);
          const double phi0 = 2.2;
          const Vec2 start = centre + (r - (ccw ? offset : -offset)) * unitVector(phi0);
          VirtualVehicleController ctrl(circle, start);
          ctrl.setArcLength(ctrl.arcLength() - behind);
          const Trajectory run = simulate(ctrl, start, 8.0);
          expectLyapunovNonIncreasing(run);
          const Vec2 p = run.position.back() - centre;
          const double tangent = std::atan2(p.y(), p.x()) + (ccw ? kPi / 2 : -kPi / 2);
          const auto& last = run.output.back();
          EXPECT_LT(std::abs(p.norm() - r), 0.01);
          EXPECT_LT((run.position.back() - circle->at(last.s).position).norm(), 0.01);
          EXPECT_LT(std::abs(angleDiff(std::atan2(last.u2, last.u1), tangent)), 0.01);
        }
      }
    }
  }
}

TEST(VirtualVehicle, EulerStepsAtTheControlCycleConverge) {
  // The way a service uses it: one step() per 20 ms cycle, the command held over the cycle.
  const Vec2 centre(0.0, 0.0);
  const auto circle = std::make_shared<CirclePath>(centre, 1.5, false);
  const Vec2 start(3.0, 0.4);
  VirtualVehicleController ctrl(circle, start);
  Vec2 p = start;
  constexpr double dt = 0.02;
  for (int i = 0; i < 500; ++i) p += dt * ctrl.step(p, dt).u();
  const auto last = ctrl.evaluate(p);
  EXPECT_LT(std::abs(p.norm() - 1.5), 0.01);
  EXPECT_LT(std::hypot(last.x_e, last.y_e), 0.02);
}

TEST(VirtualVehicle, LyapunovDerivativeIsNonPositiveWhereverTheDenominatorIsNotFloored) {
  // V̇ along the true motion of (R, s), by a central difference, at random states around a
  // sharply curved circle (c = 2.5 exceeds maxGuaranteedCurvature, so the floor is met too).
  for (bool ccw : {true, false}) {
    const auto circle = std::make_shared<CirclePath>(Vec2(0.3, -0.2), 0.4, ccw);
    const VirtualVehicleController ctrl(circle, {0.0, 0.0});
    const VirtualVehicleParams& prm = ctrl.params();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pos(-1.5, 1.5), arc(0.0, circle->length());
    int checked = 0, floored = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p(pos(rng), pos(rng));
      const double s = arc(rng);
      const auto o = ctrl.evaluateAt(p, s);
      if (o.denominator_limited) {
        ++floored;
        continue;
      }
      const double h = 1e-6;
      const Vec2 v = o.u();
      const double vdot = (ctrl.evaluateAt(p + h * v, s + h * o.s_dot).lyapunov -
                           ctrl.evaluateAt(p - h * v, s - h * o.s_dot).lyapunov) /
                          (2 * h);
      ASSERT_LE(vdot, 1e-5) << "p = " << p.transpose() << " s = " << s;
      // The closed form derived in virtualVehicleRate()'s comment.
      const double spread = 1 + std::pow(prm.k1 * o.y_e, 2);
      const double predicted =
          -prm.kp * prm.k2 * o.x_e * o.x_e +
          std::sin(o.alpha_e) * (prm.kp * o.y_e - prm.ktheta * prm.k1 * o.alpha_e / spread);
      ASSERT_NEAR(vdot, predicted, 1e-4 * (1 + std::abs(predicted)));
      ++checked;
    }
    EXPECT_GT(checked, 10000);
    EXPECT_GT(floored, 0);
  }
}

TEST(VirtualVehicle, MaxGuaranteedCurvatureIsTheTightBoundOfTheDenominator) {
  for (const VirtualVehicleParams prm :
       {VirtualVehicleParams{},
        VirtualVehicleParams{.k1 = 4.0, .kp = 1.0, .ktheta = 2.0, .min_denominator = 0.3}}) {
    const double cmax = maxGuaranteedCurvature(prm);
    double smallest_below = INFINITY, smallest_above = INFINITY;
    for (double y = -5.0; y <= 5.0; y += 1e-4) {
      const double alpha_e = exponentialApproachAngle(prm.k1, y);
      for (double sign : {1.0, -1.0}) {
        smallest_below = std::min(
            smallest_below,
            virtualVehicleRate(prm, alpha_e, 0.0, y, sign * cmax * (1 - 1e-6)).denominator);
        smallest_above =
            std::min(smallest_above,
                     virtualVehicleRate(prm, alpha_e, 0.0, y, sign * cmax * 1.01).denominator);
      }
    }
    EXPECT_GE(smallest_below, prm.min_denominator);
    EXPECT_LT(smallest_above, prm.min_denominator);
  }
}

TEST(VirtualVehicle, FlooredDenominatorKeepsTheRateFinite) {
  VirtualVehicleParams prm;
  // A state where D = 1 − k1 kθ c α_e/(kp(1 + (k1 y_e)²)) crosses zero: c α_e > 0, large c.
  const double y = -0.3;
  const double alpha_e = exponentialApproachAngle(prm.k1, y);
  for (double c = 0.0; c < 50.0; c += 0.01) {
    const auto r = virtualVehicleRate(prm, alpha_e, 0.2, y, c);
    ASSERT_TRUE(std::isfinite(r.s_dot));
    ASSERT_EQ(r.limited, r.denominator < prm.min_denominator);
    ASSERT_LE(std::abs(r.s_dot), (1.0 + prm.k2 * 0.2) / prm.min_denominator + 1e-12);
  }
  EXPECT_TRUE(virtualVehicleRate(prm, alpha_e, 0.2, y, 50.0).limited);
}

}  // namespace
}  // namespace omni::core

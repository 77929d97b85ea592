#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "core/control/desired_orientation.hpp"
#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DesiredOrientation, ConstantIsWrappedAndStill) {
  const auto r = constantOrientation(2 * kPi + 0.3);
  EXPECT_NEAR(r.angle, 0.3, 1e-12);
  EXPECT_EQ(r.rate, 0.0);
}

TEST(DesiredOrientation, RejectsInvalidParameters) {
  EXPECT_THROW(CurvatureOrientation({.coefficient = NAN}), std::invalid_argument);
  EXPECT_THROW(CurvatureOrientation({.curvature_step = 0.0}), std::invalid_argument);
  EXPECT_THROW(CurvatureOrientation({.curvature_step = -0.01}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(CurvatureOrientation().params().coefficient, 0.9);  // (4.29)
}

TEST(DesiredOrientation, OnALineItIsThePathDirection) {
  const LinePath line({1.0, 1.0}, {2.0, 3.0});
  const auto r = CurvatureOrientation().evaluate(line, 0.5, 1.0, 1.0);
  EXPECT_NEAR(r.angle, std::atan2(2.0, 1.0), 1e-12);
  EXPECT_NEAR(r.rate, 0.0, 1e-12);
  // At the ends of an open path the difference falls back to one side and stays finite.
  EXPECT_NEAR(CurvatureOrientation().evaluate(line, 0.0, 1.0, 1.0).rate, 0.0, 1e-12);
  EXPECT_NEAR(CurvatureOrientation().evaluate(line, line.length(), 1.0, 1.0).rate, 0.0, 1e-12);
}

TEST(DesiredOrientation, OnACircleItLeadsTheTangentByTheCentripetalTerm) {
  // Constant curvature ±1/r: θ_d = θ_P ± a·v²/r, turning with the tangent at ṡ/r.
  const double r = 0.8, v = 1.2, s = 1.0, s_dot = 0.9;
  for (bool ccw : {true, false}) {
    const CirclePath circle({0.0, 0.0}, r, ccw);
    const double sign = ccw ? 1.0 : -1.0;
    const auto ref = CurvatureOrientation().evaluate(circle, s, s_dot, v);
    EXPECT_NEAR(angleDiff(ref.angle, circle.at(s).heading), sign * 0.9 * v * v / r, 1e-12);
    EXPECT_NEAR(ref.rate, sign * s_dot / r, 1e-9);
    // With a = 0 it is the tangent itself.
    EXPECT_NEAR(CurvatureOrientation({.coefficient = 0.0}).evaluate(circle, s, s_dot, v).angle,
                circle.at(s).heading, 1e-12);
  }
}

TEST(DesiredOrientation, RateIsTheDerivativeOfTheAngleAlongTheEight) {
  // The eight's curvature changes quickly near its tips (from ≈ 0 to 10 1/m within 0.3 m),
  // which exercises the dc/ds term.
  const EightPath eight = EightPath::pathFollowing();
  const double v = 1.0, s_dot = 0.8;
  for (const auto& [step, tolerance] : {std::pair{1e-4, 1e-4}, std::pair{1e-3, 3e-3}}) {
    const CurvatureOrientation law({.coefficient = 0.9, .curvature_step = step});
    for (double s = 0.0; s < eight.length(); s += 0.0137) {
      const double h = 1e-5;
      const double numeric = angleDiff(law.evaluate(eight, s + h, s_dot, v).angle,
                                       law.evaluate(eight, s - h, s_dot, v).angle) /
                             (2 * h) * s_dot;
      const double rate = law.evaluate(eight, s, s_dot, v).rate;
      ASSERT_NEAR(rate, numeric, tolerance * (1.0 + std::abs(numeric))) << "s = " << s;
    }
  }
}

}  // namespace
}  // namespace omni::core

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/dribbling/dribble_orientation.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DribbleOrientation, DefaultGainIsTheThesisValue) {
  EXPECT_DOUBLE_EQ(DribbleOrientation().gain(), 0.2);  // ch. 7.4
}

TEST(DribbleOrientation, FacesAlongTheTangentOnAStraightPathOrAtRest) {
  const DribbleOrientation o;
  for (double theta_p : {-3.0, -0.4, 0.0, 1.1, 3.1}) {
    EXPECT_DOUBLE_EQ(o.desiredOrientation(theta_p, 0.0, 1.5), theta_p);  // c = 0
    EXPECT_DOUBLE_EQ(o.desiredOrientation(theta_p, 2.0, 0.0), theta_p);  // v_d = 0
  }
  EXPECT_DOUBLE_EQ(DribbleOrientation(0.0).desiredOrientation(0.7, 3.0, 2.0), 0.7);
}

TEST(DribbleOrientation, DeviationIsProportionalToTheCentripetalAcceleration) {
  const DribbleOrientation o;
  const double base = o.deviation(0.5, 1.0);
  EXPECT_GT(base, 0.0);
  EXPECT_NEAR(o.deviation(1.0, 1.0), 2.0 * base, 1e-15);   // linear in c
  EXPECT_NEAR(o.deviation(0.5, 2.0), 4.0 * base, 1e-15);   // quadratic in v_d
  EXPECT_NEAR(o.deviation(-0.5, 1.0), -base, 1e-15);       // same sign as c
  EXPECT_NEAR(o.deviation(0.5, -1.0), base, 1e-15);        // the speed's sign does not matter
  // The thesis' sinusoidal path at v_E = 1 m/s: c = 1 m⁻¹ turns the front by 0.2 rad.
  EXPECT_NEAR(o.deviation(1.0, 1.0), 0.2, 1e-15);
}

TEST(DribbleOrientation, DeviationStaysWithinAQuarterTurn) {
  const DribbleOrientation o;
  EXPECT_DOUBLE_EQ(o.deviation(100.0, 3.0), kPi / 2);
  EXPECT_DOUBLE_EQ(o.deviation(-100.0, 3.0), -kPi / 2);
  EXPECT_TRUE(std::isfinite(o.desiredOrientation(0.0, 1e300, 1e300)));
}

TEST(DribbleOrientation, DesiredOrientationIsWrapped) {
  const DribbleOrientation o;
  const double theta = o.desiredOrientation(kPi - 0.1, 1.0, 1.0);  // π + 0.1
  EXPECT_NEAR(theta, -kPi + 0.1, 1e-12);
}

TEST(DribbleOrientation, ValidatesTheGain) {
  EXPECT_THROW(DribbleOrientation{-0.1}, std::invalid_argument);
  EXPECT_THROW(DribbleOrientation{NAN}, std::invalid_argument);
  EXPECT_THROW(DribbleOrientation{INFINITY}, std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

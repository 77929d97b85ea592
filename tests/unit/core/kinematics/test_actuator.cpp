#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "core/kinematics/actuator.hpp"

namespace omni::core {
namespace {

const RobotGeometry kField = RobotGeometry::fieldPlayer();

double settledStepResponse(const TransferFunction& tf, double dt, double seconds) {
  DiscreteSisoSystem sys(tf, dt);
  double y = 0.0;
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < n; ++k) y = sys.step(1.0);
  return y;
}

TEST(ActuatorTransfer, DcGainsAreTheQuotedNearUnitValues) {
  // ERRATA: DC gains ≈ 1.012, 1.003, 0.994, quoted to three decimals (ẏ_m's is 1.00249, so
  // the quote rounds up: allow one unit of the last quoted digit).
  EXPECT_NEAR(actuatorTransferX().dcGain(), 1.012, 1e-3);
  EXPECT_NEAR(actuatorTransferY().dcGain(), 1.003, 1e-3);
  EXPECT_NEAR(actuatorTransferOmega().dcGain(), 0.994, 1e-3);
  EXPECT_LT(std::abs(actuatorTransferX().dcGain() - 1.0), 0.02);
  EXPECT_LT(std::abs(actuatorTransferY().dcGain() - 1.0), 0.02);
  EXPECT_LT(std::abs(actuatorTransferOmega().dcGain() - 1.0), 0.02);
}

TEST(ActuatorTransfer, StepResponsesSettleAtTheDcGain) {
  for (const auto& tf : {actuatorTransferX(), actuatorTransferY(), actuatorTransferOmega()}) {
    for (double dt : {0.02, 0.001}) {
      DiscreteSisoSystem sys(tf, dt);
      const int n = static_cast<int>(std::lround(10.0 / dt));
      double lo = INFINITY;
      double hi = -INFINITY;
      for (int k = 0; k < n; ++k) {
        const double y = sys.step(1.0);
        if (k * dt >= 8.0) {  // the slowest poles (real part −3.38 s⁻¹) have decayed by e^−27
          lo = std::min(lo, y);
          hi = std::max(hi, y);
        }
      }
      EXPECT_LT(hi - lo, 1e-9);
      EXPECT_NEAR(hi, tf.dcGain(), 1e-9);
    }
  }
  EXPECT_NEAR(settledStepResponse(actuatorTransferX(), 0.02, 10.0), 1.012, 5e-4);
}

TEST(ActuatorTransfer, DiscreteModelsAreStableAtEveryStep) {
  for (const auto& tf : {actuatorTransferX(), actuatorTransferY(), actuatorTransferOmega()}) {
    for (double dt : {0.02, 0.005, 0.001}) {
      const DiscreteSisoSystem sys(tf, dt);
      const Eigen::VectorXcd poles = sys.stateMatrix().eigenvalues();
      for (int i = 0; i < poles.size(); ++i) EXPECT_LT(std::abs(poles(i)), 1.0);
    }
  }
}

// The ZOH poles at 20 ms must be the ARMAX poles the continuous models came from
// (ch. 3.5.1). ω: A(z) = 1 − 1.845 z⁻¹ + 0.8736 z⁻². ẋ_m and ẏ_m: the identified A(z) has a
// negative real pole (−0.229 and −0.566) that the printed continuous model carries as a
// positive one of the same modulus, so there only |det A_d| (the product of pole moduli)
// can agree: 0.1997 and 0.4937.
TEST(ActuatorTransfer, TwentyMillisecondPolesMatchTheIdentifiedArmaxModels) {
  const DiscreteSisoSystem omega(actuatorTransferOmega(), 0.02);
  EXPECT_NEAR(omega.stateMatrix().trace(), 1.845, 2e-3);
  EXPECT_NEAR(omega.stateMatrix().determinant(), 0.8736, 2e-3);
  const DiscreteSisoSystem x(actuatorTransferX(), 0.02);
  EXPECT_NEAR(std::abs(x.stateMatrix().determinant()), 0.1997, 2e-3);
  const DiscreteSisoSystem y(actuatorTransferY(), 0.02);
  EXPECT_NEAR(std::abs(y.stateMatrix().determinant()), 0.4937, 2e-3);
}

TEST(DiscreteSisoSystem, ReproducesAnalyticStepResponses) {
  // (s + 2)/((s + 1)(s + 3)): y(t) = 2/3 − ½ e^−t − ⅙ e^−3t.
  DiscreteSisoSystem a({{1.0, 2.0}, {1.0, 4.0, 3.0}}, 0.1);
  // (2s + 1)/(s + 1) = 2 − 1/(s + 1): with feedthrough, y(t) = 1 + e^−t for t > 0.
  DiscreteSisoSystem b({{2.0, 1.0}, {1.0, 1.0}}, 0.1);
  for (int k = 1; k <= 50; ++k) {
    const double t = 0.1 * k;
    ASSERT_NEAR(a.step(1.0), 2.0 / 3 - 0.5 * std::exp(-t) - std::exp(-3 * t) / 6, 1e-12);
    ASSERT_NEAR(b.step(1.0), 1.0 + std::exp(-t), 1e-12);
  }
  a.reset();
  EXPECT_EQ(a.output(), 0.0);
  EXPECT_NEAR(a.step(0.0), 0.0, 0.0);
}

TEST(DiscreteSisoSystem, TwentyAndOneMillisecondAgreeAtCommonInstants) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> cmd(-2.0, 2.0);
  for (const auto& tf : {actuatorTransferX(), actuatorTransferY(), actuatorTransferOmega()}) {
    DiscreteSisoSystem coarse(tf, 0.02);
    DiscreteSisoSystem fine(tf, 0.001);
    for (int k = 0; k < 250; ++k) {
      const double u = cmd(rng);  // piecewise constant over each 20 ms
      const double yc = coarse.step(u);
      double yf = 0.0;
      for (int j = 0; j < 20; ++j) yf = fine.step(u);
      ASSERT_NEAR(yc, yf, 1e-10) << k;
    }
  }
}

TEST(DiscreteSisoSystem, RejectsBadArguments) {
  EXPECT_THROW(DiscreteSisoSystem(actuatorTransferX(), 0.0), std::invalid_argument);
  EXPECT_THROW(DiscreteSisoSystem(actuatorTransferX(), 20.0), std::invalid_argument);  // ms
  EXPECT_THROW(DiscreteSisoSystem(actuatorTransferX(), std::nan("")), std::invalid_argument);
  EXPECT_THROW(TransferFunction({1.0, 0.0, 0.0}, {1.0, 1.0}), std::invalid_argument);  // improper
  EXPECT_THROW(TransferFunction({1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(TransferFunction({1.0}, {1.0, NAN}), std::invalid_argument);
  EXPECT_THROW((void)TransferFunction({1.0}, {1.0, 0.0}).dcGain(), std::domain_error);
}

TEST(ActuatorModel, WheelCommandsSettleAtTheChannelGains) {
  ActuatorModel act(kField, 0.02);
  // A pure forward command loads only the ẋ_m channel: every wheel ends at 1.012× command.
  const Eigen::Vector3d forward = inverseKinematicsRobot(kField, {1.0, 0.0, 0.0});
  Eigen::Vector3d q;
  for (int k = 0; k < 500; ++k) q = act.step(forward);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(q(i), actuatorTransferX().dcGain() * forward(i), 1e-9);
  EXPECT_NEAR(q(0) / forward(0), 1.012, 5e-4);
  // Three equal wheel commands are a pure rotation: the ω channel, 0.994.
  act.reset();
  EXPECT_EQ(act.wheelSpeeds().norm(), 0.0);
  for (int k = 0; k < 500; ++k) q = act.step(Eigen::Vector3d::Constant(1.5));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(q(i), 1.5 * 0.994, 1.5 * 1e-3);
  EXPECT_NEAR(act.robotVelocity().head<2>().norm(), 0.0, 1e-12);
}

TEST(ActuatorModel, TwentyAndOneMillisecondAgreeOnWheelSpeeds) {
  ActuatorModel coarse(kField, 0.02);
  ActuatorModel fine(kField, 0.001);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> cmd(-1.9, 1.9);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d u(cmd(rng), cmd(rng), cmd(rng));
    const Eigen::Vector3d qc = coarse.step(u);
    Eigen::Vector3d qf;
    for (int j = 0; j < 20; ++j) qf = fine.step(u);
    ASSERT_LT((qc - qf).norm(), 1e-9);
  }
}

TEST(ActuatorModel, RespondsWithDelayAndNeverPassesNaN) {
  ActuatorModel act(kField, 0.02);
  const Eigen::Vector3d first = act.step({1.0, -1.0, 0.5});
  EXPECT_GT(first.norm(), 0.0);
  EXPECT_LT(first.norm(), Eigen::Vector3d(1.0, -1.0, 0.5).norm());  // a lag, not a jump
  ActuatorModel reference = act;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d q = act.step({nan, 0.3, INFINITY});
    const Eigen::Vector3d r = reference.step({0.0, 0.3, 0.0});
    ASSERT_TRUE(q.allFinite());
    ASSERT_LT((q - r).norm(), 1e-15);
  }
  EXPECT_TRUE(act.stepRobot({nan, nan, nan}).allFinite());
  EXPECT_THROW(ActuatorModel(kField, -0.02), std::invalid_argument);
}

TEST(WheelSaturation, ClipsToTheLimitAndTurnsNaNIntoZero) {
  EXPECT_EQ(saturateWheels({0.5, -1.0, 1.9}, 1.9), Eigen::Vector3d(0.5, -1.0, 1.9));
  EXPECT_EQ(saturateWheels({2.5, -3.0, 1.0}, 1.9), Eigen::Vector3d(1.9, -1.9, 1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector3d q = saturateWheels({nan, INFINITY, -INFINITY}, 1.9);
  EXPECT_EQ(q, Eigen::Vector3d(0.0, 1.9, -1.9));
  EXPECT_THROW(saturateWheels({0, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(saturateWheels({0, 0, 0}, nan), std::invalid_argument);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> d(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d in(d(rng), d(rng), d(rng));
    const Eigen::Vector3d out = saturateWheels(in, 1.9);
    ASSERT_TRUE(wheelsWithinLimit(out, 1.9));
    for (int j = 0; j < 3; ++j) {
      ASSERT_EQ(out(j), std::abs(in(j)) <= 1.9 ? in(j) : std::copysign(1.9, in(j)));
    }
  }
}

TEST(WheelSaturation, ElementwiseCheck) {
  EXPECT_TRUE(wheelsWithinLimit({1.9, -1.9, 0.0}, 1.9));
  EXPECT_FALSE(wheelsWithinLimit({1.9, -1.91, 0.0}, 1.9));
  EXPECT_TRUE(wheelsWithinLimit({1.9, -1.91, 0.0}, 1.9, 0.02));
  EXPECT_FALSE(wheelsWithinLimit({0.0, 0.0, 2.0}, 1.9));
  EXPECT_FALSE(wheelsWithinLimit({std::nan(""), 0.0, 0.0}, 1.9));
  EXPECT_FALSE(wheelsWithinLimit({0.0, INFINITY, 0.0}, 1.9));
}

}  // namespace
}  // namespace omni::core

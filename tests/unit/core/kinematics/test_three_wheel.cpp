#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/kinematics/three_wheel.hpp"

namespace omni::core {
namespace {

constexpr double kPi = std::numbers::pi;
const RobotGeometry kField = RobotGeometry::fieldPlayer();

TEST(RobotGeometry, FactoriesCarryTheThesisNumbers) {
  EXPECT_DOUBLE_EQ(kField.wheel_distance, 0.195);
  EXPECT_NEAR(kField.wheel_angle, 30.0 * kPi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(kField.max_wheel_speed, 1.9);
  const RobotGeometry keeper = RobotGeometry::goalkeeper();
  EXPECT_DOUBLE_EQ(keeper.wheel_distance, 0.21);
  EXPECT_EQ(keeper.wheel_angle, kField.wheel_angle);
  EXPECT_EQ(keeper.max_wheel_speed, kField.max_wheel_speed);
}

TEST(RobotGeometry, RejectsOutOfRangeParameters) {
  EXPECT_THROW(RobotGeometry(0.0, kPi / 6, 1.9), std::invalid_argument);
  EXPECT_THROW(RobotGeometry(195.0, kPi / 6, 1.9), std::invalid_argument);  // millimetres
  EXPECT_THROW(RobotGeometry(std::nan(""), kPi / 6, 1.9), std::invalid_argument);
  EXPECT_THROW(RobotGeometry(0.195, 0.0, 1.9), std::invalid_argument);
  EXPECT_THROW(RobotGeometry(0.195, kPi / 2, 1.9), std::invalid_argument);
  EXPECT_THROW(RobotGeometry(0.195, 30.0, 1.9), std::invalid_argument);  // degrees
  EXPECT_THROW(RobotGeometry(0.195, kPi / 6, -1.9), std::invalid_argument);
  EXPECT_THROW(RobotGeometry(0.195, kPi / 6, INFINITY), std::invalid_argument);
  EXPECT_NO_THROW(RobotGeometry(0.195, kPi / 6, 1.9));
}

TEST(Kinematics, ForwardAndInverseAreMutualInversesAtEveryOrientation) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-4 * kPi, 4 * kPi);
  std::uniform_real_distribution<double> speed(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const double theta = angle(rng);
    const Eigen::Vector3d v(speed(rng), speed(rng), 3.0 * speed(rng));
    const Eigen::Vector3d q(speed(rng), speed(rng), speed(rng));
    ASSERT_LT((forwardKinematicsWorld(kField, inverseKinematicsWorld(kField, v, theta), theta) - v)
                  .norm(), 1e-12);
    ASSERT_LT((inverseKinematicsWorld(kField, forwardKinematicsWorld(kField, q, theta), theta) - q)
                  .norm(), 1e-12);
    ASSERT_LT((forwardKinematicsRobot(kField, inverseKinematicsRobot(kField, v)) - v).norm(), 1e-12);
    ASSERT_LT((inverseKinematicsRobot(kField, forwardKinematicsRobot(kField, q)) - q).norm(), 1e-12);
    // ERRATA's check: (3.3) times (3.24) is the identity for every θ.
    ASSERT_TRUE((worldForwardJacobian(kField, theta) * worldInverseJacobian(kField, theta))
                    .isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  }
}

TEST(Kinematics, MatricesMatchThePrintedEquations) {
  const double d = kField.wheel_angle;
  const double l = kField.wheel_distance;
  for (double theta : {-2.5, -0.3, 0.0, 0.9, 3.1}) {
    Eigen::Matrix3d printed_324;  // (3.24)
    printed_324 << std::cos(theta + d), std::sin(theta + d), l,
        -std::cos(theta - d), -std::sin(theta - d), l,
        std::sin(theta), -std::cos(theta), l;
    Eigen::Matrix3d printed_33;  // (3.3)
    printed_33 << 2.0 / 3 * std::cos(theta + d), -2.0 / 3 * std::cos(theta - d), 2.0 / 3 * std::sin(theta),
        2.0 / 3 * std::sin(theta + d), -2.0 / 3 * std::sin(theta - d), -2.0 / 3 * std::cos(theta),
        1 / (3 * l), 1 / (3 * l), 1 / (3 * l);
    EXPECT_TRUE(worldInverseJacobian(kField, theta).isApprox(printed_324, 1e-12)) << theta;
    EXPECT_TRUE(worldForwardJacobian(kField, theta).isApprox(printed_33, 1e-12)) << theta;
  }
}

TEST(Kinematics, PureRotationDrivesAllWheelsAtLwOmega) {
  for (double omega : {-4.0, 0.5, 7.0}) {
    const Eigen::Vector3d q = inverseKinematicsWorld(kField, {0.0, 0.0, omega}, 1.234);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(q(i), 0.195 * omega, 1e-12);
    // Three equal wheel speeds never translate the robot, at any orientation.
    const Eigen::Vector3d v = forwardKinematicsWorld(kField, Eigen::Vector3d::Constant(1.0), -0.7);
    EXPECT_NEAR(v.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(v.z(), 1.0 / 0.195, 1e-12);
  }
}

TEST(Kinematics, EachWheelRollsAlongItsOwnDirection) {
  // Rolling directions 30°, 150°, 270° (ERRATA), 120° apart.
  const double rolling[3] = {kPi / 6, 5 * kPi / 6, 3 * kPi / 2};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d along(std::cos(rolling[i]), std::sin(rolling[i]), 0.0);
    const Eigen::Vector3d q = inverseKinematicsRobot(kField, 2.0 * along);
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(q(j), i == j ? 2.0 : -1.0, 1e-12);  // cos 120° = −½
    const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
    EXPECT_NEAR(inverseKinematicsRobot(kField, across)(i), 0.0, 1e-12);
  }
  // The world version at θ: the same wheel pattern when the world motion is rotated by θ.
  const double theta = 0.8;
  const Eigen::Vector3d world(std::cos(theta + kPi / 6), std::sin(theta + kPi / 6), 0.0);
  EXPECT_NEAR(inverseKinematicsWorld(kField, world, theta)(0), 1.0, 1e-12);
}

TEST(TopSpeed, IsTwoPointOneNineWithoutRotationAndReachedAtZeroDegrees) {
  const double top = topTranslationSpeed(kField, 0.0);
  EXPECT_NEAR(top, 2.0 * 1.9 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(top, 2.19, 5e-3);
  const Eigen::Vector3d q = inverseKinematicsRobot(kField, {top, 0.0, 0.0});
  EXPECT_NEAR(q.cwiseAbs().maxCoeff(), 1.9, 1e-12);
  EXPECT_NEAR(maxTranslationSpeed(kField, 0.0, 0.0), top, 1e-12);
  EXPECT_NEAR(maxTranslationSpeed(kField, kPi / 3, 0.0), top, 1e-12);
  EXPECT_NEAR(maxTranslationSpeed(kField, kPi / 2, 0.0), 1.9, 1e-12);  // along the back wheel
}

TEST(TopSpeed, NoDirectionExceedsItWithoutAWheelExceedingTheLimit) {
  const double top = topTranslationSpeed(kField, 0.0);
  for (int k = 0; k < 3600; ++k) {
    const double phi = -kPi + 2 * kPi * k / 3600.0;
    const Eigen::Vector3d dir(std::cos(phi), std::sin(phi), 0.0);
    ASSERT_GT(inverseKinematicsRobot(kField, 1.0001 * top * dir).cwiseAbs().maxCoeff(), 1.9) << phi;
    ASSERT_LE(maxTranslationSpeed(kField, phi, 0.0), top + 1e-12);
  }
}

TEST(TopSpeed, DirectionalBoundIsExactForRandomRotation) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> rate(-9.5, 9.5);  // L_w|ω| < 1.9
  for (int i = 0; i < 5000; ++i) {
    const double phi = angle(rng);
    const double omega = rate(rng);
    const double v = maxTranslationSpeed(kField, phi, omega);
    const Eigen::Vector3d dir(std::cos(phi), std::sin(phi), 0.0);
    const Eigen::Vector3d at = inverseKinematicsRobot(kField, v * dir + Eigen::Vector3d(0, 0, omega));
    ASSERT_LE(at.cwiseAbs().maxCoeff(), 1.9 + 1e-12);
    ASSERT_NEAR(at.cwiseAbs().maxCoeff(), 1.9, 1e-12);  // some wheel at the limit
    const Eigen::Vector3d beyond =
        inverseKinematicsRobot(kField, (v + 1e-6) * dir + Eigen::Vector3d(0, 0, omega));
    ASSERT_GT(beyond.cwiseAbs().maxCoeff(), 1.9);
  }
  EXPECT_EQ(maxTranslationSpeed(kField, 0.3, 10.0), 0.0);  // 0.195·10 > 1.9
}

// (3.32) is the best direction's speed under the symmetric bounds (3.29–3.31); checked by a
// brute-force scan over directions, also for a δ other than 30° (the crossing argument).
TEST(TopSpeed, MatchesABruteForceScanOfTheSymmetricBounds) {
  for (double delta_deg : {30.0, 20.0, 41.0}) {
    const RobotGeometry g(0.2, delta_deg * kPi / 180.0, 1.9);
    const double rolling[3] = {g.wheel_angle, kPi - g.wheel_angle, -kPi / 2};
    for (double omega : {0.0, 2.0, -5.0}) {
      double best = 0.0;
      for (int k = 0; k < 200000; ++k) {
        const double phi = 2 * kPi * k / 200000.0;
        double worst = 0.0;
        for (double b : rolling) worst = std::max(worst, std::abs(std::cos(phi - b)));
        const double symmetric = (1.9 - 0.2 * std::abs(omega)) / worst;
        best = std::max(best, symmetric);
        // The exact bound of (3.26–3.28) contains the symmetric one.
        if (k % 100 == 0) {
          ASSERT_GE(maxTranslationSpeed(g, phi, omega), symmetric - 1e-12);
        }
      }
      // The scan can only miss the kink at the optimum by its grid step (3e-5 rad).
      EXPECT_GE(topTranslationSpeed(g, omega), best - 1e-12) << delta_deg << " " << omega;
      EXPECT_NEAR(topTranslationSpeed(g, omega), best, 5e-5) << delta_deg << " " << omega;
    }
  }
  EXPECT_EQ(topTranslationSpeed(kField, 20.0), 0.0);
}

TEST(TopSpeed, RotatingCanBeatTheSymmetricBoundInAFavourableDirection) {
  // Along φ = 90° the back wheel carries the whole translation against the rotation:
  // q̇ = (½v + L_wω, ½v + L_wω, −v + L_wω). With L_wω = 1.9/3 both limits bind at v = 2·1.9·2/3.
  const double omega = 1.9 / 3 / 0.195;
  EXPECT_NEAR(maxTranslationSpeed(kField, kPi / 2, omega), 1.9 * 4.0 / 3.0, 1e-12);
  EXPECT_LT(topTranslationSpeed(kField, omega), maxTranslationSpeed(kField, kPi / 2, omega));
}

TEST(Goalkeeper, DiffersOnlyByWheelDistance) {
  const RobotGeometry keeper = RobotGeometry::goalkeeper();
  const Eigen::Vector3d translation(0.7, -1.1, 0.0);
  EXPECT_LT((inverseKinematicsRobot(keeper, translation) - inverseKinematicsRobot(kField, translation))
                .norm(), 1e-15);
  const Eigen::Vector3d spin(0.0, 0.0, 2.0);
  EXPECT_NEAR(inverseKinematicsRobot(keeper, spin)(2) / inverseKinematicsRobot(kField, spin)(2),
              0.21 / 0.195, 1e-12);
  EXPECT_DOUBLE_EQ(topTranslationSpeed(keeper, 0.0), topTranslationSpeed(kField, 0.0));
  EXPECT_LT(topTranslationSpeed(keeper, 3.0), topTranslationSpeed(kField, 3.0));
}

}  // namespace
}  // namespace omni::core

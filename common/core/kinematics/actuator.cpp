#include "core/kinematics/actuator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <unsupported/Eigen/MatrixFunctions>

namespace omni::core {
namespace {

using Poly = std::vector<double>;

Poly multiply(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  }
  return c;
}

double evaluateAtZero(const Poly& p) { return p.back(); }

// Leading zeros would make the degree test and the realization wrong.
Poly stripLeadingZeros(Poly p) {
  auto first = std::find_if(p.begin(), p.end(), [](double v) { return v != 0.0; });
  if (first == p.end()) return {0.0};
  return {first, p.end()};
}

double checkedStep(double dt, const char* who) {
  if (!(dt > 0.0 && dt <= 1.0)) {
    throw std::invalid_argument(std::string(who) + ": dt must be in (0, 1] s");
  }
  return dt;
}

double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

TransferFunction::TransferFunction(std::vector<double> num, std::vector<double> den)
    : numerator(stripLeadingZeros(std::move(num))), denominator(stripLeadingZeros(std::move(den))) {
  auto finite = [](const Poly& p) {
    return std::all_of(p.begin(), p.end(), [](double v) { return std::isfinite(v); });
  };
  if (!finite(numerator) || !finite(denominator)) {
    throw std::invalid_argument("TransferFunction: coefficients must be finite");
  }
  if (denominator.size() == 1 && denominator[0] == 0.0) {
    throw std::invalid_argument("TransferFunction: denominator must not be zero");
  }
  if (numerator.size() > denominator.size()) {
    throw std::invalid_argument("TransferFunction: must be proper (deg numerator <= deg denominator)");
  }
}

double TransferFunction::dcGain() const {
  const double den0 = evaluateAtZero(denominator);
  if (den0 == 0.0) throw std::domain_error("TransferFunction: pole at s = 0, no DC gain");
  return evaluateAtZero(numerator) / den0;
}

// (3.19) actuator dynamics, ẋ_m channel.
TransferFunction actuatorTransferX() {
  return {multiply({8.7948}, {1.0, 58.47}), multiply({1.0, 73.66}, {1.0, 6.897})};
}

// (3.20) actuator dynamics, ẏ_m channel.
TransferFunction actuatorTransferY() {
  return {multiply({2.4525}, multiply({1.0, 48.83}, {1.0, 6.185})),
          multiply({1.0, 28.45}, {1.0, 6.837, 25.97})};
}

// (3.21) actuator dynamics, ω channel.
TransferFunction actuatorTransferOmega() {
  return {multiply({1.667}, {1.0, 45.37}), {1.0, 6.759, 76.11}};
}

DiscreteSisoSystem::DiscreteSisoSystem(const TransferFunction& tf, double dt)
    : dt_(checkedStep(dt, "DiscreteSisoSystem")) {
  const int n = static_cast<int>(tf.denominator.size()) - 1;
  const double lead = tf.denominator.front();
  // Monic denominator s^n + a1 s^(n−1) + … + an; numerator padded to n + 1 coefficients.
  Eigen::VectorXd a(n + 1);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
  for (int i = 0; i <= n; ++i) a(i) = tf.denominator[static_cast<std::size_t>(i)] / lead;
  const int pad = n + 1 - static_cast<int>(tf.numerator.size());
  for (std::size_t i = 0; i < tf.numerator.size(); ++i) {
    b(pad + static_cast<int>(i)) = tf.numerator[i] / lead;
  }

  d_ = b(0);
  ad_.resize(n, n);
  bd_.resize(n);
  c_.resize(n);
  x_ = Eigen::VectorXd::Zero(n);
  if (n == 0) return;  // a pure gain: y = D u

  // Controllable canonical form: first row −a1 … −an, ones on the subdiagonal, B = e1,
  // C_i = b_i − b0·a_i (the b0 part is the feedthrough D).
  Eigen::MatrixXd ac = Eigen::MatrixXd::Zero(n, n);
  ac.row(0) = -a.tail(n).transpose();
  for (int i = 1; i < n; ++i) ac(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) c_(i) = b(i + 1) - d_ * a(i + 1);

  // Exact zero-order hold: exp of the augmented matrix [A B; 0 0]·dt.
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
  aug.topLeftCorner(n, n) = ac * dt;
  aug(0, n) = dt;
  const Eigen::MatrixXd e = aug.exp();
  ad_ = e.topLeftCorner(n, n);
  bd_ = e.topRightCorner(n, 1);
}

double DiscreteSisoSystem::step(double u) {
  if (x_.size() > 0) x_ = ad_ * x_ + bd_ * u;
  // With the input still held at the end of the step, D acts on the same u.
  output_ = (x_.size() > 0 ? c_.dot(x_) : 0.0) + d_ * u;
  return output_;
}

void DiscreteSisoSystem::reset() {
  x_.setZero();
  output_ = 0.0;
}

ActuatorModel::ActuatorModel(const RobotGeometry& geometry, double dt)
    : geometry_(geometry), dt_(checkedStep(dt, "ActuatorModel")),
      channels_{DiscreteSisoSystem(actuatorTransferX(), dt),
                DiscreteSisoSystem(actuatorTransferY(), dt),
                DiscreteSisoSystem(actuatorTransferOmega(), dt)} {}

Eigen::Vector3d ActuatorModel::step(const Eigen::Vector3d& commanded_wheel_speeds) {
  const Eigen::Vector3d q = commanded_wheel_speeds.unaryExpr(&finiteOrZero);
  stepRobot(forwardKinematicsRobot(geometry_, q));
  return wheelSpeeds();
}

Eigen::Vector3d ActuatorModel::stepRobot(const Eigen::Vector3d& commanded_robot_velocity) {
  for (int i = 0; i < 3; ++i) {
    channels_[static_cast<std::size_t>(i)].step(finiteOrZero(commanded_robot_velocity(i)));
  }
  return robotVelocity();
}

Eigen::Vector3d ActuatorModel::robotVelocity() const {
  return {channels_[0].output(), channels_[1].output(), channels_[2].output()};
}

Eigen::Vector3d ActuatorModel::wheelSpeeds() const {
  return inverseKinematicsRobot(geometry_, robotVelocity());
}

void ActuatorModel::reset() {
  for (auto& c : channels_) c.reset();
}

Eigen::Vector3d saturateWheels(const Eigen::Vector3d& wheel_speeds, double max_wheel_speed) {
  if (!(max_wheel_speed > 0.0) || !std::isfinite(max_wheel_speed)) {
    throw std::invalid_argument("saturateWheels: max_wheel_speed must be positive and finite");
  }
  return wheel_speeds.unaryExpr([max_wheel_speed](double q) {
    if (std::isnan(q)) return 0.0;
    return std::clamp(q, -max_wheel_speed, max_wheel_speed);
  });
}

bool wheelsWithinLimit(const Eigen::Vector3d& wheel_speeds, double max_wheel_speed,
                       double tolerance) {
  const double limit = max_wheel_speed + tolerance;
  // Written so that a NaN anywhere (speeds, limit) yields false.
  return (wheel_speeds.array().abs() <= limit).all();
}

}  // namespace omni::core

#include "field_sim/identified_plant.hpp"

#include <stdexcept>

namespace omni::field_sim {
namespace {

double checkedDt(double dt) {
  if (!(dt > 0.0 && dt <= 0.01)) {
    throw std::invalid_argument("IdentifiedPlant: dt must be in (0, 0.01] s");
  }
  return dt;
}

}  // namespace

IdentifiedPlant::IdentifiedPlant(const core::RobotGeometry& geometry, const Pose2& pose, double dt)
    : actuators_(geometry, checkedDt(dt)) {
  reset(pose);
}

void IdentifiedPlant::step(const Eigen::Vector3d& commanded) {
  const Eigen::Vector3d before = state_.velocity;
  actuators_.step(commanded);
  state_.velocity = actuators_.robotVelocity();
  // (3.2) over the substep with the mean velocity at the mid-step heading: second order, and
  // the substep is 1 ms.
  const double h = actuators_.dt();
  const Eigen::Vector3d mean = 0.5 * (before + state_.velocity);
  const double mid_heading = state_.pose.theta + 0.5 * h * mean.z();
  const Vec2 world = core::robotToWorldVelocity(mean.head<2>(), mid_heading);
  state_.pose.x += h * world.x();
  state_.pose.y += h * world.y();
  state_.pose.theta = core::wrapAngle(state_.pose.theta + h * mean.z());
}

void IdentifiedPlant::setPosition(const Vec2& position) {
  state_.pose.x = position.x();
  state_.pose.y = position.y();
}

void IdentifiedPlant::reset(const Pose2& pose) {
  actuators_.reset();
  state_ = core::RobotState{pose, Eigen::Vector3d::Zero()};
}

}  // namespace omni::field_sim

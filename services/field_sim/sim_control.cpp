#include "field_sim/sim_control.hpp"

#include <cmath>
#include <stdexcept>

namespace omni::field_sim {
namespace {

constexpr double kMaxBallSpeed = 20.0;  // [m/s]; the kicker reaches 10

bool finite(const msg::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::optional<std::string> apply(FieldSimulation& sim, const msg::SimControl& c) {
  switch (c.kind()) {
    case msg::SIM_CONTROL_PLACE_BALL: {
      if (!finite(c.position()) || !finite(c.velocity())) return "ball placement not finite";
      if (std::hypot(c.velocity().x(), c.velocity().y()) > kMaxBallSpeed) return "ball placement faster than 20 m/s";
      sim.placeBall(Vec2(c.position().x(), c.position().y()), Vec2(c.velocity().x(), c.velocity().y()));
      return std::nullopt;
    }
    case msg::SIM_CONTROL_PLACE_ROBOT: {
      const msg::Pose2D& p = c.pose();
      sim.placeRobot(RobotKey{c.team(), c.robot()}, Pose2{p.x(), p.y(), p.theta()});
      return std::nullopt;
    }
  }
  return "unknown sim/control kind " + std::to_string(static_cast<int>(c.kind()));
}

}  // namespace

std::optional<std::string> applySimControl(FieldSimulation& sim, const msg::SimControl& control,
                                           SimControlCounters& counters) {
  std::optional<std::string> problem;
  try {
    problem = apply(sim, control);
  } catch (const std::invalid_argument& e) {
    problem = e.what();  // outside the walls, unknown robot, pose not finite
  }
  if (problem) {
    ++counters.invalid;
  } else if (control.kind() == msg::SIM_CONTROL_PLACE_BALL) {
    ++counters.balls;
  } else {
    ++counters.robots;
  }
  return problem;
}

}  // namespace omni::field_sim

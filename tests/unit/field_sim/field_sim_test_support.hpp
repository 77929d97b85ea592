#pragma once
// Builders shared by the field_sim tests.

#include <vector>

#include "field_sim/field_config.hpp"
#include "field_sim/field_simulation.hpp"

namespace omni::field_sim::test {

/// A quiet MSL field: the given robots, no obstacles, the ball parked in a far corner, sensor
/// noise at its defaults.
inline FieldSimConfig quietConfig(std::vector<RobotConfig> robots = {}) {
  FieldSimConfig c;
  c.robots = std::move(robots);
  c.ball.initial_position = {-8.5, 5.5};
  return c;
}

inline RobotConfig robotAt(std::uint8_t team, std::uint8_t id, double x, double y, double theta,
                           bool goalkeeper = false) {
  RobotConfig r;
  r.key = {team, id};
  r.goalkeeper = goalkeeper;
  r.initial_pose = {x, y, theta};
  return r;
}

inline RobotCommand drive(RobotKey key, std::uint64_t tick, double vx, double vy, double omega,
                          int kick = 0) {
  return {key, tick, vx, vy, omega, kick};
}

/// Steps `ticks` times, each with the same robot-frame command for every listed robot.
inline const TickResult& runConstant(FieldSimulation& sim, const std::vector<RobotKey>& keys,
                                     double vx, double vy, double omega, int ticks) {
  for (int k = 0; k < ticks; ++k) {
    std::vector<RobotCommand> cmds;
    for (RobotKey key : keys) cmds.push_back(drive(key, sim.tick(), vx, vy, omega));
    sim.step(cmds);
  }
  return sim.latest();
}

/// Steps `ticks` times without commands.
inline const TickResult& runIdle(FieldSimulation& sim, int ticks) {
  for (int k = 0; k < ticks; ++k) sim.step({});
  return sim.latest();
}

}  // namespace omni::field_sim::test

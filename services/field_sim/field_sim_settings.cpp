#include "field_sim/field_sim_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::field_sim {
namespace {

// Kick-off-like default formation: team 0 on the −x half, team 1 on the +x half, the
// goalkeeper (robot 1) on its goal line.
core::Pose2 defaultPose(const FieldGeometry& field, int team, int robot) {
  const double side = team == 0 ? -1.0 : 1.0;
  const double half = field.length / 2.0;
  if (robot == 1) return {side * (half - 0.5), 0.0, team == 0 ? 0.0 : M_PI};
  const double x = side * half * (0.25 + 0.12 * ((robot - 2) % 3));
  const double y = ((robot % 2) ? 1.0 : -1.0) * field.width * 0.15 * ((robot - 1) / 2 + 1) * 0.8;
  return {x, y, team == 0 ? 0.0 : M_PI};
}

}  // namespace

void declareFieldSimKeys(frame::ConfigSchema& s) {
  s.choice("field_sim.field", {"msl", "lab"}, "field: MSL 18 x 12 m or the 5.1 x 4.2 m lab")
      .defaults("msl");
  s.integer("field_sim.seed", "seed of every noise stream").range(0, 2147483647).defaults(1);
  s.choice("field_sim.plant", {"dynamic", "identified"},
           "robot plant: rigid-body dynamics with motor PI loops, or the identified (3.19-3.21)")
      .defaults("dynamic");
  s.numbers("field_sim.team0_robots", "robot numbers of team 0").length(0, 8).defaults(
      std::vector<double>{1.0});
  s.numbers("field_sim.team1_robots", "robot numbers of team 1").length(0, 8).defaults(
      std::vector<double>{});
  s.numbers("field_sim.start_poses",
            "x, y, theta per robot (team 0 in order, then team 1); empty: a formation")
      .length(0, 48).defaults(std::vector<double>{});
  s.integer("field_sim.goalkeeper", "robot number that is each team's goalkeeper; 0: none")
      .range(0, 8).defaults(0);
  s.numbers("field_sim.ball", "initial ball position x, y [m]").length(2).defaults(
      std::vector<double>{0.0, 0.0});
  s.number("field_sim.lockstep_timeout_ms", "longest wait of a tick for all robots [ms]")
      .range(1, 60000).defaults(500.0);
  s.number("field_sim.startup_timeout_ms", "longest wait for the boards before tick 1 [ms]")
      .range(1, 600000).defaults(30000.0);
  s.integer("field_sim.max_ticks", "stop after this many ticks; 0: run until stopped")
      .range(0, 2147483647).defaults(0);
}

FieldSimSettings readFieldSimSettings(const frame::Config& c) {
  FieldSimSettings out;
  FieldSimConfig& sim = out.sim;
  sim.field = FieldGeometry::preset(c.get<std::string>("field_sim.field"));
  sim.seed = static_cast<std::uint64_t>(c.get<int>("field_sim.seed"));
  sim.plant.kind = plantKindFromName(c.get<std::string>("field_sim.plant"));
  const int keeper = c.get<int>("field_sim.goalkeeper");
  const auto poses = c.get<std::vector<double>>("field_sim.start_poses");
  std::size_t index = 0;
  for (int team = 0; team < 2; ++team) {
    const std::string key = "field_sim.team" + std::to_string(team) + "_robots";
    for (double id : c.get<std::vector<double>>(key)) {
      if (id < 1 || id > 8 || id != std::floor(id)) {
        throw std::invalid_argument(key + ": expected robot numbers 1..8, got " + std::to_string(id));
      }
      RobotConfig robot;
      robot.key = {static_cast<std::uint8_t>(team), static_cast<std::uint8_t>(id)};
      robot.goalkeeper = static_cast<int>(id) == keeper;
      if (!poses.empty()) {
        if (poses.size() < 3 * (index + 1)) {
          throw std::invalid_argument("field_sim.start_poses: expected 3 numbers per robot");
        }
        robot.initial_pose = {poses[3 * index], poses[3 * index + 1], poses[3 * index + 2]};
      } else {
        robot.initial_pose = defaultPose(sim.field, team, static_cast<int>(id));
      }
      sim.robots.push_back(robot);
      ++index;
    }
  }
  const auto ball = c.get<std::vector<double>>("field_sim.ball");
  sim.ball.initial_position = {ball[0], ball[1]};
  out.lockstep_timeout_ms = c.get<double>("field_sim.lockstep_timeout_ms");
  out.startup_timeout_ms = c.get<double>("field_sim.startup_timeout_ms");
  out.max_ticks = static_cast<std::uint64_t>(c.get<int>("field_sim.max_ticks"));
  validate(sim);
  return out;
}

}  // namespace omni::field_sim

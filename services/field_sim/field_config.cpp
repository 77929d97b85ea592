#include "field_sim/field_config.hpp"

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace omni::field_sim {
namespace {

void require(bool ok, const std::string& field, const char* expected) {
  if (!ok) throw std::invalid_argument("FieldSimConfig: " + field + " must be " + expected);
}

// Negated comparisons, so NaN fails every check.
bool inRange(double v, double lo, double hi) { return v >= lo && v <= hi; }
bool inOpenLow(double v, double lo, double hi) { return v > lo && v <= hi; }
bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

void validateField(const FieldGeometry& f) {
  require(inRange(f.length, 1.0, 100.0), "field.length", "in [1, 100] m");
  require(inRange(f.width, 1.0, 100.0), "field.width", "in [1, 100] m");
  require(inRange(f.wall_margin, 0.1, 10.0), "field.wall_margin", "in [0.1, 10] m");
  require(inRange(f.goal_width, 0.0, f.width), "field.goal_width", "in [0, field.width] m");
  require(inRange(f.goal_depth, 0.0, f.wall_margin), "field.goal_depth",
          "in [0, field.wall_margin] m (the goal must fit inside the border wall)");
  require(inRange(f.centre_circle_radius, 0.0, 0.5 * std::min(f.length, f.width)),
          "field.centre_circle_radius", "in [0, min(length, width)/2] m");
  require(inRange(f.penalty_area_width, 0.0, f.width), "field.penalty_area_width",
          "in [0, field.width] m");
  require(inRange(f.penalty_area_depth, 0.0, 0.5 * f.length), "field.penalty_area_depth",
          "in [0, field.length/2] m");
  require(inRange(f.goal_area_width, 0.0, f.width), "field.goal_area_width", "in [0, field.width] m");
  require(inRange(f.goal_area_depth, 0.0, 0.5 * f.length), "field.goal_area_depth",
          "in [0, field.length/2] m");
}

void validatePlant(const PlantConfig& p) {
  require(p.substeps_per_tick >= 1 && p.substeps_per_tick <= 1000, "plant.substeps_per_tick",
          "in [1, 1000]");
  if (p.gains) {
    require(inOpenLow(p.gains->kp, 0.0, 1e4), "plant.gains.kp", "in (0, 1e4] N m/(m/s)");
    require(inRange(p.gains->ki, 0.0, 1e5), "plant.gains.ki", "in [0, 1e5] N m/m");
    require(inOpenLow(p.gains->setpoint_weight, 0.0, 1.0), "plant.gains.setpoint_weight",
            "in (0, 1]");
  }
  require(inOpenLow(p.translation_pole, 0.0, 1000.0), "plant.translation_pole",
          "in (0, 1000] rad/s");
  require(inOpenLow(p.integral_pole, 0.0, 1000.0), "plant.integral_pole", "in (0, 1000] rad/s");
  require(inOpenLow(p.stall_torque, 0.0, 100.0), "plant.stall_torque", "in (0, 100] N m");
}

void validateBall(const BallConfig& b) {
  require(inRange(b.radius, 0.01, 0.5), "ball.radius", "in [0.01, 0.5] m");
  require(inRange(b.rolling_deceleration, 0.0, 10.0), "ball.rolling_deceleration",
          "in [0, 10] m/s^2");
  require(inRange(b.wall_restitution, 0.0, 1.0), "ball.wall_restitution", "in [0, 1]");
  require(inRange(b.robot_restitution, 0.0, 1.0), "ball.robot_restitution", "in [0, 1]");
  require(inRange(b.obstacle_restitution, 0.0, 1.0), "ball.obstacle_restitution", "in [0, 1]");
  require(finite(b.initial_position), "ball.initial_position", "finite");
  require(finite(b.initial_velocity) && b.initial_velocity.norm() <= 20.0, "ball.initial_velocity",
          "finite with speed <= 20 m/s");
}

void validateBody(const RobotBodyConfig& b, double ball_radius) {
  require(inRange(b.radius, 0.05, 1.0), "body.radius", "in [0.05, 1] m");
  require(inRange(b.indentation_fraction, 0.0, 0.5), "body.indentation_fraction", "in [0, 0.5]");
  require(inOpenLow(b.mouth_half_angle, 0.0, 1.5), "body.mouth_half_angle", "in (0, 1.5] rad");
  require(inRange(b.capture_half_angle, 0.0, b.mouth_half_angle), "body.capture_half_angle",
          "in [0, body.mouth_half_angle] rad");
  require(inRange(b.capture_speed, 0.0, 10.0), "body.capture_speed", "in [0, 10] m/s");
  require(inRange(b.max_pull_acceleration, 0.0, 100.0), "body.max_pull_acceleration",
          "in [0, 100] m/s^2");
  require(inRange(b.lateral_grip_acceleration, 0.0, 100.0), "body.lateral_grip_acceleration",
          "in [0, 100] m/s^2");
  require(inRange(b.lateral_per_push, 0.0, 10.0), "body.lateral_per_push", "in [0, 10]");
  require(inRange(b.recapture_delay, 0.0, 10.0), "body.recapture_delay", "in [0, 10] s");
  require(inRange(b.kick_reach, 0.0, 0.5), "body.kick_reach", "in [0, 0.5] m");
  require(inOpenLow(b.kick_half_width, 0.0, b.radius + ball_radius), "body.kick_half_width",
          "in (0, body.radius + ball.radius] m");
  require(inRange(b.max_kick_speed, 0.0, 30.0), "body.max_kick_speed", "in [0, 30] m/s");
}

void validateSensors(const SensorConfig& s) {
  require(inOpenLow(s.vision_range, 0.0, 50.0), "sensors.vision_range", "in (0, 50] m");
  auto noise = [](const DetectionNoise& n, const std::string& name) {
    require(inRange(n.sigma_base, 0.0, 10.0), name + ".sigma_base", "in [0, 10] m");
    require(inRange(n.sigma_per_metre, 0.0, 1.0), name + ".sigma_per_metre", "in [0, 1]");
    require(inRange(n.bearing_sigma, 0.0, 1.0), name + ".bearing_sigma", "in [0, 1] rad");
    require(n.miss_probability >= 0.0 && n.miss_probability < 1.0, name + ".miss_probability",
            "in [0, 1)");
    require(inRange(n.false_positive_rate, 0.0, 20.0), name + ".false_positive_rate",
            "in [0, 20] per frame");
  };
  noise(s.ball, "sensors.ball");
  noise(s.obstacles, "sensors.obstacles");
  noise(s.lines, "sensors.lines");
  require(s.line_scan_rays >= 1 && s.line_scan_rays <= 360, "sensors.line_scan_rays", "in [1, 360]");
  require(inRange(s.wheel_speed_sigma, 0.0, 1.0), "sensors.wheel_speed_sigma", "in [0, 1] m/s");
  require(inOpenLow(s.encoder_counts_per_metre, 0.0, 1e8), "sensors.encoder_counts_per_metre",
          "in (0, 1e8]");
}

void validateObstacle(const ObstacleConfig& o, const std::string& name) {
  require(inRange(o.radius, 0.01, 5.0), name + ".radius", "in [0.01, 5] m");
  require(finite(o.position), name + ".position", "finite");
  if (o.motion == ObstacleMotion::kLinear) {
    require(finite(o.end), name + ".end", "finite");
    require(inRange(o.speed, 0.0, 10.0), name + ".speed", "in [0, 10] m/s");
  }
  if (o.motion == ObstacleMotion::kCircular) {
    require(inRange(o.track_radius, 0.0, 50.0), name + ".track_radius", "in [0, 50] m");
    require(inRange(o.angular_speed, -10.0, 10.0), name + ".angular_speed", "in [-10, 10] rad/s");
    require(std::isfinite(o.phase), name + ".phase", "finite");
  }
}

bool insideWalls(const FieldGeometry& f, const Vec2& p) {
  return std::abs(p.x()) <= 0.5 * f.length + f.wall_margin &&
         std::abs(p.y()) <= 0.5 * f.width + f.wall_margin;
}

}  // namespace

FieldGeometry FieldGeometry::msl() { return {}; }

FieldGeometry FieldGeometry::lab() {
  FieldGeometry f;
  f.length = 5.1;
  f.width = 4.2;
  f.wall_margin = 0.4;
  f.goal_width = 1.0;
  f.goal_depth = 0.35;
  f.centre_circle_radius = 0.6;
  f.penalty_area_width = 0.0;
  f.penalty_area_depth = 0.0;
  f.goal_area_width = 0.0;
  f.goal_area_depth = 0.0;
  return f;
}

FieldGeometry FieldGeometry::preset(std::string_view name) {
  if (name == "msl") return msl();
  if (name == "lab") return lab();
  throw std::invalid_argument("FieldGeometry::preset: unknown field '" + std::string(name) +
                              "', expected \"msl\" or \"lab\"");
}

PlantKind plantKindFromName(std::string_view name) {
  if (name == "dynamic") return PlantKind::kDynamic;
  if (name == "identified") return PlantKind::kIdentified;
  throw std::invalid_argument("plantKindFromName: unknown plant '" + std::string(name) +
                              "', expected \"dynamic\" or \"identified\"");
}

void validate(const FieldSimConfig& c) {
  require(inOpenLow(c.tick_s, 0.0, 1.0), "tick_s", "in (0, 1] s");
  require(inRange(c.command_hold_s, 0.0, 10.0), "command_hold_s", "in [0, 10] s");
  validateField(c.field);
  validatePlant(c.plant);
  require(c.tick_s / c.plant.substeps_per_tick <= 0.005, "plant.substeps_per_tick",
          "large enough for substeps of at most 5 ms (no tunnelling)");
  validateBall(c.ball);
  validateBody(c.body, c.ball.radius);
  validateSensors(c.sensors);
  require(inOpenLow(c.limits.max_speed, 0.0, 100.0), "limits.max_speed", "in (0, 100] m/s");
  require(inOpenLow(c.limits.max_omega, 0.0, 1000.0), "limits.max_omega", "in (0, 1000] rad/s");
  require(insideWalls(c.field, c.ball.initial_position), "ball.initial_position",
          "inside the border wall");

  require(c.robots.size() <= 16, "robots", "at most 16 entries (8 per team)");
  std::set<RobotKey> keys;
  for (std::size_t i = 0; i < c.robots.size(); ++i) {
    const RobotConfig& r = c.robots[i];
    const std::string name = "robots[" + std::to_string(i) + "]";
    require(r.key.team <= 1, name + ".key.team", "0 or 1");
    require(r.key.id >= 1 && r.key.id <= 8, name + ".key.id", "in [1, 8]");
    require(keys.insert(r.key).second, name + ".key", "unique");
    const Pose2& p = r.initial_pose;
    require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta) &&
                insideWalls(c.field, p.position()),
            name + ".initial_pose", "finite and inside the border wall");
  }
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    validateObstacle(c.obstacles[i], "obstacles[" + std::to_string(i) + "]");
  }
}

}  // namespace omni::field_sim

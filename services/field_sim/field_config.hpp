#pragma once
// The field simulator's configuration: one plain struct per concern, every default documented
// with where it comes from, and validate() that rejects a bad field by name. A YAML front-end
// fills these structs; the simulation never reads files itself.

#include <cstdint>
#include <numbers>
#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.hpp"
#include "core/kinematics/dynamics.hpp"
#include "field_sim/drive_command.hpp"

namespace omni::field_sim {

using core::Pose2;
using core::Vec2;

/// Field dimensions [m]. The world frame has its origin at the centre spot, x along the field's
/// length (goals at x = ±length/2), y to the left.
struct FieldGeometry {
  double length = 18.0;      ///< between the goal lines
  double width = 12.0;       ///< between the touch lines
  double wall_margin = 1.0;  ///< the border wall stands this far outside the lines
  double goal_width = 2.0;   ///< between the posts (inside)
  double goal_depth = 0.6;   ///< goal box behind the goal line; must fit inside the margin
  double centre_circle_radius = 2.0;
  double penalty_area_width = 6.5;  ///< 0 width: not marked
  double penalty_area_depth = 2.25;
  double goal_area_width = 3.5;  ///< 0 width: not marked
  double goal_area_depth = 0.75;

  /// RoboCup MSL: 18 × 12 m, walls 1 m out, 2 m goals; line layout of the MSL rules.
  static FieldGeometry msl();
  /// The thesis' laboratory (ch. 4.4, 7.4): 5.1 × 4.2 m. The thesis marks no goals or areas
  /// there; this preset adds 1 m goals 0.35 m deep, walls 0.4 m out and a 0.6 m centre circle
  /// so that goal and line-point code paths run in the lab too.
  static FieldGeometry lab();
  /// "msl" or "lab"; throws std::invalid_argument naming the accepted names otherwise.
  static FieldGeometry preset(std::string_view name);
};

/// Which plant moves the simulated robots (see robot_plant.hpp for the design discussion).
enum class PlantKind {
  kDynamic,     ///< per-wheel PI motor controllers on the rigid-body model (3.16–3.18)
  kIdentified,  ///< the identified actuator dynamics (3.19–3.21) driving the kinematics
};
/// "dynamic" | "identified"; throws std::invalid_argument otherwise.
PlantKind plantKindFromName(std::string_view name);

/// Gains of the per-wheel 2-DOF PI speed loop: u = kp (b·q̇_c − q̇) + ki ∫(q̇_c − q̇) dt,
/// u in N·m of motor torque, speeds in m/s. b = 1 is the textbook PI.
struct MotorGains {
  double kp;               ///< [N·m/(m/s)]
  double ki;               ///< [N·m/m]
  double setpoint_weight;  ///< b, in (0, 1]
};

/// The robot plant and its integration.
struct PlantConfig {
  PlantKind kind = PlantKind::kDynamic;
  /// Physics substeps per tick: 20 gives the 1 ms step of the issue; a robot at 2.2 m/s moves
  /// 2.2 mm and a 10 m/s ball 1 cm per substep, far less than any body's radius.
  int substeps_per_tick = 20;
  /// Body and drive parameters of the dynamic plant (kinematics/dynamics.hpp documents them).
  core::DynamicParameters dynamics = core::DynamicParameters::attemptoDefaults();
  /// Unset: motorGainsForPoles(geometry, dynamics, translation_pole, integral_pole).
  std::optional<MotorGains> gains;
  /// Dominant closed-loop pole of a translation [rad/s]: 6.897 is the slow pole of (3.19).
  double translation_pole = 6.897;
  /// Second closed-loop pole [rad/s], cancelled by the set-point zero; sets how fast the
  /// integrator rejects load (friction, pushing).
  double integral_pole = 30.0;
  /// Motor stall torque [N·m]: a maxon RE 30 (60 W, 24 V) stalls at ≈ 1 N·m. The torque falls
  /// linearly to 0 at the wheel's no-load speed, which is q̇_m (8170 rpm / 18 · 2π · 0.04 m ≈
  /// 1.9 m/s, the thesis' wheel limit).
  double stall_torque = 1.0;
};

/// The ball [SI units].
struct BallConfig {
  double radius = 0.11;  ///< FIFA size 5 (68–70 cm circumference), the MSL ball
  /// Rolling friction as a constant deceleration: a rolled ball on MSL carpet loses ≈ 0.3–0.5
  /// m/s per second; 0.4 is the middle.
  double rolling_deceleration = 0.4;
  double wall_restitution = 0.6;      ///< border wall and goal frame
  double robot_restitution = 0.5;     ///< robot bodies (bumpers)
  double obstacle_restitution = 0.5;  ///< obstacles
  Vec2 initial_position = Vec2::Zero();
  Vec2 initial_velocity = Vec2::Zero();
};

/// Robot body, kicker and dribbler (robot_front.hpp explains the model).
struct RobotBodyConfig {
  double radius = 0.25;  ///< collision circle; MSL robots fit in 0.52 × 0.52 m
  /// Field players' front indentation as a fraction of the ball's diameter (thesis ch. 2:
  /// "a depth of one third of the ball's diameter"); goalkeepers have a flat front.
  double indentation_fraction = 1.0 / 3.0;
  /// Half-angle of the front opening seen from the robot centre [rad]; the contact profile
  /// rises from the indentation floor at 0 to the plain body at this bearing.
  double mouth_half_angle = 0.5;
  /// A ball can be caught (held) if it touches the front within this bearing [rad].
  double capture_half_angle = 0.3;
  /// A ball is caught only if its speed relative to the front is below this [m/s];
  /// faster balls bounce.
  double capture_speed = 0.5;
  /// Dribbler force limits as ball accelerations [m/s²] (assumptions; the thesis gives none):
  /// the foam pad holds against pulling up to max_pull, and sideways up to lateral_grip plus
  /// lateral_per_push times the pushing acceleration. A pressed ball is held sideways by the
  /// indentation's rim, whose normal is tilted up to acos(1 − h/r_b) = 70.5° from the push axis
  /// for h = D/3 (tan = 2.8); 2 leaves room for the sponges giving way.
  double max_pull_acceleration = 0.3;
  double lateral_grip_acceleration = 0.5;
  double lateral_per_push = 2.0;
  /// After a kick or a lost ball the robot cannot catch the ball again for this long [s].
  double recapture_delay = 0.2;
  /// Kicker: the ball must be within this distance of the front surface [m] ...
  double kick_reach = 0.05;
  /// ... and this far off the robot's x axis [m] (the kicker rod is ≈ 4 cm wide; the pad
  /// around it still transfers the kick).
  double kick_half_width = 0.08;
  /// Ball speed at strength 128 [m/s] (thesis ch. 2: "nearly 10 m/s"); linear in strength.
  double max_kick_speed = 10.0;
};

/// One simulated robot.
struct RobotConfig {
  RobotKey key;
  bool goalkeeper = false;  ///< L_w = 0.21 m and a flat front instead of the field player's
  Pose2 initial_pose;
};

/// How an obstacle moves.
enum class ObstacleMotion {
  kStatic,    ///< stays at `position`
  kLinear,    ///< back and forth between `position` and `end` at `speed`
  kCircular,  ///< on a circle around `position` of `track_radius`, at `angular_speed`
};

/// A circular obstacle (a robot-sized black box or a person).
struct ObstacleConfig {
  double radius = 0.25;
  ObstacleMotion motion = ObstacleMotion::kStatic;
  Vec2 position = Vec2::Zero();
  Vec2 end = Vec2::Zero();     ///< kLinear only
  double speed = 0.0;          ///< kLinear only [m/s]
  double track_radius = 0.0;   ///< kCircular only [m]
  double angular_speed = 0.0;  ///< kCircular only [rad/s], counter-clockwise positive
  double phase = 0.0;          ///< kCircular: start angle on the track [rad]
};

/// Noise of one kind of vision feature: range σ = sigma_base + sigma_per_metre · d (an
/// omnidirectional camera's metric error grows with distance), a bearing σ, misses and
/// false positives.
struct DetectionNoise {
  double sigma_base;           ///< a [m]
  double sigma_per_metre;      ///< b [m/m]
  double bearing_sigma;        ///< [rad]
  double miss_probability;     ///< per feature and frame, [0, 1)
  double false_positive_rate;  ///< expected spurious features per frame (Poisson), ≥ 0
};

/// Feature-level sensors.
struct SensorConfig {
  double vision_range = 5.0;  ///< [m]; features farther away are never reported
  bool occlusion = true;      ///< other robots and obstacles hide what is behind them
  /// Ball: 2 cm + 4 %, 0.01 rad, 5 % misses, one false ball every 50 frames.
  DetectionNoise ball{0.02, 0.04, 0.01, 0.05, 0.02};
  /// Obstacles: 3 cm + 5 %, 0.015 rad, 5 % misses, one false obstacle every 50 frames.
  DetectionNoise obstacles{0.03, 0.05, 0.015, 0.05, 0.02};
  bool line_points = true;
  int line_scan_rays = 16;  ///< radial scan lines (robot frame, evenly spaced, from the heading)
  /// Line points: 1 cm + 2 %, 0.005 rad, 10 % misses, no false positives.
  DetectionNoise lines{0.01, 0.02, 0.005, 0.1, 0.0};
  double wheel_speed_sigma = 0.01;  ///< [m/s] on the reported actual wheel speeds
  /// 500-line encoder ×4 (quadrature) × 18:1 gear per wheel turn of 2π·0.04 m.
  double encoder_counts_per_metre = 500.0 * 4.0 * 18.0 / (2.0 * std::numbers::pi * 0.04);
};

/// Everything the simulation needs.
struct FieldSimConfig {
  std::uint64_t seed = 1;       ///< every noise stream derives from it
  double tick_s = 0.02;         ///< one lockstep tick (the 20 ms cycle)
  double command_hold_s = 0.1;  ///< a robot without a fresh valid command keeps its last one this long
  FieldGeometry field;
  PlantConfig plant;
  RobotBodyConfig body;
  BallConfig ball;
  std::vector<RobotConfig> robots;
  std::vector<ObstacleConfig> obstacles;
  SensorConfig sensors;
  CommandLimits limits;
};

/// Throws std::invalid_argument naming the first bad field (e.g. "robots[1].key.id") and its
/// expected range. Checks ranges, unique robot keys, goals inside the walls and initial
/// positions inside the walls.
void validate(const FieldSimConfig& config);

}  // namespace omni::field_sim

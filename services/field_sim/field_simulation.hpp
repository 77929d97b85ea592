#pragma once
// field_sim's logic: the whole simulated field, advanced one lockstep tick at a time.
//
// FieldSimulation owns N robots (plant, front, sensors, noise stream each), the ball, the
// obstacles and the field layout. step() takes one command per robot for the current tick,
// runs substeps_per_tick physics substeps (1 ms by default) and returns the ground truth,
// the events and every robot's sensor output at the new tick. It is pure and deterministic:
// no clocks, threads or I/O; the same config (seed included) and the same command sequence
// give bit-identical results. main.cpp binds it to DDS; LockstepGate decides when to call
// step().
//
// One substep: plants advance; robots are pushed out of each other (half each), out of
// obstacles and out of the walls and goal frames (two passes); then the ball: a held ball
// follows its robot while the dribbler can hold it (robot_front.hpp), a free one rolls;
// pending kicks fire if the ball is in a kicker's region; a free ball bounces off robots
// (or is caught), obstacles and walls; goal and out are detected.
//
// Commands: a valid command for the current tick drives its robot for this tick (its kick is
// armed for the tick and fires in the first substep the ball is in the kick region). A robot
// without one keeps its last valid command (without the kick) while that command is younger
// than command_hold_s, then stops (zero command). Invalid, stale, early, duplicate and
// unknown-robot commands are counted (TickResult::commands) and never applied. Commands are
// wheel-saturated at q̇_m before they reach the plant.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "field_sim/ball.hpp"
#include "field_sim/field_config.hpp"
#include "field_sim/field_layout.hpp"
#include "field_sim/ground_truth.hpp"
#include "field_sim/noise.hpp"
#include "field_sim/obstacles.hpp"
#include "field_sim/robot_front.hpp"
#include "field_sim/robot_plant.hpp"
#include "field_sim/vision_sensor.hpp"
#include "field_sim/wheel_feedback.hpp"

namespace omni::field_sim {

/// The simulated field; see the file comment.
class FieldSimulation {
 public:
  /// Validates the config (std::invalid_argument naming the field) and builds tick 0: robots
  /// at rest at their initial poses, the ball at its initial state; latest() then holds the
  /// tick-0 truth and sensor output the robots answer first.
  explicit FieldSimulation(FieldSimConfig config);

  /// Advances one tick with the given commands (any order, any number); returns the result
  /// at the new tick, valid until the next call.
  const TickResult& step(const std::vector<RobotCommand>& commands);
  /// The most recent result (tick 0 before the first step).
  const TickResult& latest() const { return latest_; }

  /// Ticks completed; commands for this tick are the current ones.
  std::uint64_t tick() const { return tick_; }
  double time() const { return static_cast<double>(tick_) * config_.tick_s; }
  double substepLength() const { return substep_; }

  /// Puts the ball at `position` with `velocity`, free (a referee's drop or a test setup);
  /// goal/out detection re-arms if it is inside the lines. Takes effect from the next step.
  /// Throws std::invalid_argument unless both are finite and the position is inside the walls.
  void placeBall(const Vec2& position, const Vec2& velocity = Vec2::Zero());
  /// Puts a robot at rest at `pose` (its command history stays). Throws
  /// std::invalid_argument for an unknown robot or a pose that is not finite or outside the walls.
  void placeRobot(RobotKey key, const Pose2& pose);

  const FieldSimConfig& config() const { return config_; }
  const FieldLayout& layout() const { return layout_; }
  /// The robots' keys in configuration order.
  std::vector<RobotKey> robotKeys() const;

 private:
  struct Robot {
    RobotConfig config;
    std::unique_ptr<RobotPlant> plant;
    RobotFront front;
    WheelEncoders encoders;
    NoiseStream noise;
    std::optional<RobotCommand> last_valid{};
    CommandSource source = CommandSource::kStopped;
    Eigen::Vector3d command = Eigen::Vector3d::Zero();
    Eigen::Vector3d wheel_command = Eigen::Vector3d::Zero();
    int pending_kick = 0;            // strength armed for this tick, 0 = none
    double no_capture_until = -1.0;  // [s] sim time
    Eigen::Vector3d travel = Eigen::Vector3d::Zero();  // wheel travel this tick [m]
  };
  // (kind, a, b) of a touching pair, for collision events on contact onset.
  using ContactKey = std::tuple<CollisionKind, int, int>;

  int indexOf(RobotKey key) const;
  void applyCommands(const std::vector<RobotCommand>& commands);
  void resolveRobotContacts(double t);
  void noteContact(const ContactKey& key, double t, const Vec2& where);
  void forgetSeparatedContacts(double t);
  void updateBall(double t);
  void fireKicks(double t);
  void releaseBall(double t);
  bool heldBallBlocked(double t) const;
  void bounceBall(double t);
  void detectGoalAndOut(double t);
  Vec2 pointVelocity(const Robot& robot, const Vec2& point) const;
  void buildResult();

  FieldSimConfig config_;
  FieldLayout layout_;
  VisionSensor vision_;
  double substep_;
  std::vector<Robot> robots_;
  std::vector<MovingObstacle> obstacles_;
  BallState ball_;
  std::optional<int> holder_;
  Vec2 hold_offset_ = Vec2::Zero();  // robot frame
  std::optional<int> last_touch_;
  bool ball_events_armed_ = true;
  std::set<ContactKey> contacts_;
  std::vector<FieldEvent> events_;
  CommandCounters counters_;
  std::uint64_t tick_ = 0;
  TickResult latest_;
};

}  // namespace omni::field_sim

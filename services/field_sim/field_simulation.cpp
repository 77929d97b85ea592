#include "field_sim/field_simulation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/kinematics/actuator.hpp"
#include "core/kinematics/three_wheel.hpp"

namespace omni::field_sim {
namespace {

core::RobotGeometry geometryFor(const RobotConfig& r) {
  return r.goalkeeper ? core::RobotGeometry::goalkeeper() : core::RobotGeometry::fieldPlayer();
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool insideWalls(const FieldGeometry& f, const Vec2& p) {
  return std::abs(p.x()) <= 0.5 * f.length + f.wall_margin &&
         std::abs(p.y()) <= 0.5 * f.width + f.wall_margin;
}

}  // namespace

FieldSimulation::FieldSimulation(FieldSimConfig config)
    : config_((validate(config), std::move(config))), layout_(config_.field),
      vision_(config_.sensors, config_.body.radius),
      substep_(config_.tick_s / config_.plant.substeps_per_tick) {
  robots_.reserve(config_.robots.size());
  for (const RobotConfig& rc : config_.robots) {
    Pose2 pose = rc.initial_pose;
    pose.theta = core::wrapAngle(pose.theta);
    const double depth =
        rc.goalkeeper ? 0.0 : config_.body.indentation_fraction * 2.0 * config_.ball.radius;
    robots_.push_back(Robot{.config = rc,
                            .plant = makePlant(config_.plant, geometryFor(rc), pose, substep_),
                            .front = RobotFront(config_.body, config_.ball.radius, depth),
                            .encoders = WheelEncoders(config_.sensors.encoder_counts_per_metre,
                                                      config_.sensors.wheel_speed_sigma),
                            .noise = NoiseStream(robotStreamSeed(config_.seed, rc.key))});
  }
  for (const ObstacleConfig& oc : config_.obstacles) obstacles_.emplace_back(oc);
  ball_ = {config_.ball.initial_position, config_.ball.initial_velocity};
  ball_events_armed_ = layout_.insideLines(ball_.position);
  buildResult();
}

std::vector<RobotKey> FieldSimulation::robotKeys() const {
  std::vector<RobotKey> keys;
  for (const Robot& r : robots_) keys.push_back(r.config.key);
  return keys;
}

int FieldSimulation::indexOf(RobotKey key) const {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].config.key == key) return static_cast<int>(i);
  }
  return -1;
}

void FieldSimulation::placeBall(const Vec2& position, const Vec2& velocity) {
  if (!finite(position) || !finite(velocity) || !insideWalls(config_.field, position)) {
    throw std::invalid_argument(
        "FieldSimulation::placeBall: position and velocity must be finite, the position inside "
        "the border wall");
  }
  ball_ = {position, velocity};
  holder_.reset();
  ball_events_armed_ = layout_.insideLines(position);
}

void FieldSimulation::placeRobot(RobotKey key, const Pose2& pose) {
  const int i = indexOf(key);
  if (i < 0) {
    throw std::invalid_argument("FieldSimulation::placeRobot: unknown robot " + toString(key));
  }
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) ||
      !insideWalls(config_.field, pose.position())) {
    throw std::invalid_argument(
        "FieldSimulation::placeRobot: pose must be finite and inside the border wall");
  }
  Pose2 p = pose;
  p.theta = core::wrapAngle(p.theta);
  robots_[static_cast<std::size_t>(i)].plant->reset(p);
  if (holder_ == i) holder_.reset();
}

void FieldSimulation::applyCommands(const std::vector<RobotCommand>& commands) {
  std::vector<std::optional<RobotCommand>> fresh(robots_.size());
  std::vector<bool> answered(robots_.size(), false);
  for (const RobotCommand& c : commands) {
    const int i = indexOf(c.robot);
    CommandStatus status = CommandStatus::kAccepted;
    if (i < 0) {
      status = CommandStatus::kUnknownRobot;
    } else if (c.tick < tick_) {
      status = CommandStatus::kStale;
    } else if (c.tick > tick_) {
      status = CommandStatus::kEarly;
    } else if (answered[static_cast<std::size_t>(i)]) {
      status = CommandStatus::kDuplicate;
    } else {
      answered[static_cast<std::size_t>(i)] = true;
      if (commandValid(c, config_.limits)) {
        fresh[static_cast<std::size_t>(i)] = c;
      } else {
        status = CommandStatus::kInvalid;
      }
    }
    counters_.count(status);
  }

  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    r.pending_kick = 0;
    if (fresh[i]) {
      r.last_valid = fresh[i];
      r.source = CommandSource::kFresh;
      r.pending_kick = fresh[i]->kick_strength;
    } else if (r.last_valid && static_cast<double>(tick_ - r.last_valid->tick) * config_.tick_s <
                                   config_.command_hold_s - 1e-9) {
      r.source = CommandSource::kHeld;
    } else {
      r.source = CommandSource::kStopped;
    }
    r.command = r.source == CommandSource::kStopped
                    ? Eigen::Vector3d::Zero()
                    : Eigen::Vector3d(r.last_valid->vx, r.last_valid->vy, r.last_valid->omega);
    const core::RobotGeometry& g = r.plant->geometry();
    r.wheel_command = core::saturateWheels(core::inverseKinematicsRobot(g, r.command),
                                           g.max_wheel_speed);
  }
}

const TickResult& FieldSimulation::step(const std::vector<RobotCommand>& commands) {
  events_.clear();
  applyCommands(commands);
  for (Robot& r : robots_) r.travel.setZero();
  const double t0 = time();
  for (int s = 0; s < config_.plant.substeps_per_tick; ++s) {
    const double t = t0 + (s + 1) * substep_;
    for (Robot& r : robots_) {
      const Eigen::Vector3d before = r.plant->wheelSpeeds();
      r.plant->step(r.wheel_command);
      r.travel += 0.5 * substep_ * (before + r.plant->wheelSpeeds());
    }
    resolveRobotContacts(t);
    updateBall(t);
  }
  ++tick_;
  buildResult();
  return latest_;
}

Vec2 FieldSimulation::pointVelocity(const Robot& robot, const Vec2& point) const {
  const core::RobotState& s = robot.plant->state();
  const Vec2 v = core::robotToWorldVelocity(s.velocity.head<2>(), s.pose.theta);
  const Vec2 arm = point - s.pose.position();
  return v + s.velocity.z() * Vec2(-arm.y(), arm.x());
}

void FieldSimulation::buildResult() {
  TickResult out;
  out.tick = tick_;
  out.time = time();
  const double t = out.time;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const Robot& r = robots_[i];
    const core::RobotState& s = r.plant->state();
    RobotTruth truth;
    truth.robot = r.config.key;
    truth.pose = s.pose;
    truth.velocity = s.velocity;
    truth.world_velocity = core::robotToWorldVelocity(s.velocity.head<2>(), s.pose.theta);
    truth.command = r.command;
    truth.wheel_commanded = r.wheel_command;
    truth.wheel_actual = r.plant->wheelSpeeds();
    truth.motor_torques = r.plant->motorTorques();
    truth.source = r.source;
    truth.holds_ball = holder_ == static_cast<int>(i);
    out.robots.push_back(truth);
  }
  out.ball.position = ball_.position;
  out.ball.velocity = ball_.velocity;
  if (holder_) out.ball.held_by = robots_[static_cast<std::size_t>(*holder_)].config.key;
  if (last_touch_) out.ball.last_touch = robots_[static_cast<std::size_t>(*last_touch_)].config.key;
  for (const MovingObstacle& o : obstacles_) {
    out.obstacles.push_back({o.position(t), o.velocity(t), o.radius()});
  }
  out.events = events_;
  out.commands = counters_;

  VisionScene scene;
  scene.ball = ball_.position;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    scene.bodies.push_back({out.robots[i].pose.position(), config_.body.radius,
                            FeatureOrigin::kRobot, static_cast<int>(i)});
  }
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    scene.bodies.push_back({out.obstacles[k].position, out.obstacles[k].radius,
                            FeatureOrigin::kObstacle, static_cast<int>(k)});
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    RobotSensing sensing;
    sensing.robot = r.config.key;
    sensing.tick = tick_;
    vision_.sense(out.robots[i].pose, static_cast<int>(i), scene, layout_, r.noise, sensing);
    sensing.wheels = r.encoders.update(r.travel, r.plant->wheelSpeeds(), r.noise);
    out.sensing.push_back(std::move(sensing));
  }
  latest_ = std::move(out);
}

}  // namespace omni::field_sim

// FieldSimulation's substep physics: robot contacts, the ball, kicks, goals and outs.

#include <algorithm>
#include <cmath>
#include <iterator>

#include "field_sim/field_simulation.hpp"

namespace omni::field_sim {
namespace {

// A pair that touched stays "in contact" until it is this far apart, so a robot resting
// against another does not produce an event per substep.
constexpr double kContactRelease = 0.01;  // [m]
// A ball this close to a robot's surface counts as touching it (resting contact), so a ball
// laid against the front can be caught.
constexpr double kBallTouch = 1e-4;  // [m]

}  // namespace

void FieldSimulation::noteContact(const ContactKey& key, double t, const Vec2& where) {
  if (!contacts_.insert(key).second) return;
  FieldEvent e;
  e.kind = EventKind::kCollision;
  e.time = t;
  e.position = where;
  e.collision = std::get<0>(key);
  e.robot = robots_[static_cast<std::size_t>(std::get<1>(key))].config.key;
  if (e.collision == CollisionKind::kRobotRobot) {
    e.other_robot = robots_[static_cast<std::size_t>(std::get<2>(key))].config.key;
  } else if (e.collision == CollisionKind::kRobotObstacle) {
    e.obstacle = std::get<2>(key);
  }
  events_.push_back(e);
}

void FieldSimulation::resolveRobotContacts(double t) {
  const double r = config_.body.radius;
  const int n = static_cast<int>(robots_.size());
  std::vector<Vec2> p(robots_.size());
  for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = robots_[static_cast<std::size_t>(i)].plant->state().pose.position();

  // Two passes settle a robot squeezed between two others or against a wall.
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < n; ++i) {
      auto& pi = p[static_cast<std::size_t>(i)];
      for (int j = i + 1; j < n; ++j) {
        auto& pj = p[static_cast<std::size_t>(j)];
        const Contact c = circleCircleContact(pi, r, pj, r);
        if (!c.touching) continue;
        // Equal robots: each moves half the overlap.
        pi += 0.5 * c.depth * c.normal;
        pj -= 0.5 * c.depth * c.normal;
        noteContact({CollisionKind::kRobotRobot, i, j}, t, 0.5 * (pi + pj));
      }
      for (std::size_t k = 0; k < obstacles_.size(); ++k) {
        const Vec2 centre = obstacles_[k].position(t);
        const Contact c = circleCircleContact(pi, r, centre, obstacles_[k].radius());
        if (!c.touching) continue;
        pi += c.depth * c.normal;  // obstacles are kinematic: the robot yields fully
        noteContact({CollisionKind::kRobotObstacle, i, static_cast<int>(k)}, t, pi - r * c.normal);
      }
      for (const Segment& s : layout_.solids()) {
        const Contact c = circleSegmentContact(pi, r, s);
        if (!c.touching) continue;
        pi += c.depth * c.normal;
        noteContact({CollisionKind::kRobotWall, i, 0}, t, pi - r * c.normal);
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    RobotPlant& plant = *robots_[static_cast<std::size_t>(i)].plant;
    if (p[static_cast<std::size_t>(i)] != plant.state().pose.position()) {
      plant.setPosition(p[static_cast<std::size_t>(i)]);
    }
  }
  forgetSeparatedContacts(t);
}

void FieldSimulation::forgetSeparatedContacts(double t) {
  const double r = config_.body.radius;
  auto position = [this](int i) {
    return robots_[static_cast<std::size_t>(i)].plant->state().pose.position();
  };
  for (auto it = contacts_.begin(); it != contacts_.end();) {
    const auto [kind, a, b] = *it;
    double gap = 0.0;
    if (kind == CollisionKind::kRobotRobot) {
      gap = (position(a) - position(b)).norm() - 2.0 * r;
    } else if (kind == CollisionKind::kRobotObstacle) {
      const MovingObstacle& o = obstacles_[static_cast<std::size_t>(b)];
      gap = (position(a) - o.position(t)).norm() - r - o.radius();
    } else {
      gap = INFINITY;
      for (const Segment& s : layout_.solids()) {
        gap = std::min(gap, (position(a) - closestPointOnSegment(s, position(a))).norm() - r);
      }
    }
    it = gap > kContactRelease ? contacts_.erase(it) : std::next(it);
  }
}

void FieldSimulation::releaseBall(double t) {
  if (!holder_) return;
  robots_[static_cast<std::size_t>(*holder_)].no_capture_until = t + config_.body.recapture_delay;
  holder_.reset();
}

void FieldSimulation::updateBall(double t) {
  const double decel = config_.ball.rolling_deceleration;
  if (holder_) {
    const Robot& r = robots_[static_cast<std::size_t>(*holder_)];
    const Pose2& pose = r.plant->state().pose;
    const Vec2 position = pose.toParent(hold_offset_);
    const Vec2 velocity = pointVelocity(r, position);
    // What the dribbler must add to what the carpet does to the ball by itself.
    const Vec2 front_accel = (velocity - ball_.velocity) / substep_;
    const double speed = ball_.velocity.norm();
    const Vec2 rolling_accel = speed > 0.0 ? Vec2(-decel * ball_.velocity / speed) : Vec2::Zero();
    const Vec2 push_axis = (position - pose.position()).normalized();
    if (r.front.canHold(front_accel - rolling_accel, push_axis)) {
      ball_ = {position, velocity};
      last_touch_ = holder_;
    } else {
      releaseBall(t);
      ball_ = rollFreely(ball_, decel, substep_);
    }
  } else {
    ball_ = rollFreely(ball_, decel, substep_);
  }

  fireKicks(t);
  if (holder_ && heldBallBlocked(t)) releaseBall(t);
  if (!holder_) bounceBall(t);
  detectGoalAndOut(t);
}

void FieldSimulation::fireKicks(double t) {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    if (r.pending_kick <= 0) continue;
    const Pose2& pose = r.plant->state().pose;
    if (!r.front.inKickRegion(pose.toLocal(ball_.position))) continue;
    const double speed = r.front.kickSpeed(r.pending_kick);
    ball_.velocity = pointVelocity(r, ball_.position) + speed * core::unitVector(pose.theta);
    if (holder_) releaseBall(t);
    r.no_capture_until = t + config_.body.recapture_delay;
    last_touch_ = static_cast<int>(i);
    FieldEvent e;
    e.kind = EventKind::kKick;
    e.time = t;
    e.position = ball_.position;
    e.robot = r.config.key;
    e.kick_strength = r.pending_kick;
    e.kick_speed = speed;
    events_.push_back(e);
    r.pending_kick = 0;
    return;  // one kick per substep: the ball has left every other kicker's region
  }
}

bool FieldSimulation::heldBallBlocked(double t) const {
  const double rb = config_.ball.radius;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (static_cast<int>(i) == *holder_) continue;
    const Robot& other = robots_[i];
    const Pose2& pose = other.plant->state().pose;
    const Vec2 local = pose.toLocal(ball_.position);
    if (local.norm() < other.front.contactDistance(std::atan2(local.y(), local.x()))) return true;
  }
  for (const MovingObstacle& o : obstacles_) {
    if (circleCircleContact(ball_.position, rb, o.position(t), o.radius()).touching) return true;
  }
  for (const Segment& s : layout_.solids()) {
    if (circleSegmentContact(ball_.position, rb, s).touching) return true;
  }
  return false;
}

void FieldSimulation::bounceBall(double t) {
  const BallConfig& bc = config_.ball;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    Robot& r = robots_[i];
    const Pose2& pose = r.plant->state().pose;
    const Vec2 local = pose.toLocal(ball_.position);
    const double d = local.norm();
    const double bearing = std::atan2(local.y(), local.x());
    const double reach = r.front.contactDistance(bearing);
    if (d >= reach + kBallTouch) continue;
    const Vec2 n = d > 1e-9 ? Vec2((ball_.position - pose.position()) / d)
                            : core::unitVector(pose.theta);
    if (d < reach) ball_.position = pose.position() + reach * n;
    const Vec2 surface = pointVelocity(r, ball_.position);
    last_touch_ = static_cast<int>(i);
    const bool catchable = !holder_ && t >= r.no_capture_until &&
                           r.front.inCaptureZone(pose.toLocal(ball_.position)) &&
                           (ball_.velocity - surface).norm() <= config_.body.capture_speed;
    if (catchable) {
      holder_ = static_cast<int>(i);
      hold_offset_ = pose.toLocal(ball_.position);
      ball_.velocity = surface;
      continue;
    }
    ball_.velocity = bounceVelocity(ball_.velocity, surface, n, bc.robot_restitution);
  }
  if (holder_) return;  // caught: it moves with its robot from now on
  for (const MovingObstacle& o : obstacles_) {
    const Contact c = circleCircleContact(ball_.position, bc.radius, o.position(t), o.radius());
    if (!c.touching) continue;
    ball_.position += c.depth * c.normal;
    ball_.velocity = bounceVelocity(ball_.velocity, o.velocity(t), c.normal, bc.obstacle_restitution);
  }
  // Walls last: whatever else pushed the ball, it stays inside the field's enclosure.
  for (const Segment& s : layout_.solids()) {
    const Contact c = circleSegmentContact(ball_.position, bc.radius, s);
    if (!c.touching) continue;
    ball_.position += c.depth * c.normal;
    ball_.velocity = bounceVelocity(ball_.velocity, Vec2::Zero(), c.normal, bc.wall_restitution);
  }
}

void FieldSimulation::detectGoalAndOut(double t) {
  const double rb = config_.ball.radius;
  if (!ball_events_armed_) {
    ball_events_armed_ = layout_.insideLines(ball_.position);
    return;
  }
  const int side = layout_.goalSide(ball_.position, rb);
  const bool out = side == 0 && layout_.whollyOut(ball_.position, rb);
  if (side == 0 && !out) return;
  FieldEvent e;
  e.kind = side != 0 ? EventKind::kGoal : EventKind::kBallOut;
  e.time = t;
  e.position = ball_.position;
  e.goal_side = side;
  if (last_touch_) e.last_touch = robots_[static_cast<std::size_t>(*last_touch_)].config.key;
  events_.push_back(e);
  ball_events_armed_ = false;
}

}  // namespace omni::field_sim

#include "field_sim/sim_messages.hpp"

#include "msg/basic_types.h"

namespace omni::field_sim {
namespace {

msg::Vec2 vec(const Vec2& v) {
  msg::Vec2 m;
  m.x(v.x());
  m.y(v.y());
  return m;
}

constexpr std::uint8_t kNoTeam = 255;

msg::SimEventKind kindOf(EventKind k) {
  switch (k) {
    case EventKind::kGoal: return msg::SIM_EVENT_GOAL;
    case EventKind::kBallOut: return msg::SIM_EVENT_BALL_OUT;
    case EventKind::kKick: return msg::SIM_EVENT_KICK;
    case EventKind::kCollision: return msg::SIM_EVENT_COLLISION;
  }
  return msg::SIM_EVENT_COLLISION;
}

}  // namespace

msg::SimSensing toSensingMessage(const RobotSensing& sensing, std::int64_t stamp_ns) {
  msg::SimSensing m;
  m.team(sensing.robot.team);
  m.robot(sensing.robot.id);
  m.tick(sensing.tick);
  msg::VisionFeatures& f = m.features();
  f.robot(sensing.robot.id);
  f.seq(static_cast<std::uint32_t>(sensing.tick));
  f.stamp_ns(stamp_ns);
  for (const BallFeature& b : sensing.balls) {
    msg::BallCandidate c;
    c.position(vec(b.position));
    c.confidence(b.confidence);
    f.balls().push_back(c);
  }
  for (const ObstacleFeature& o : sensing.obstacles) {
    msg::ObstacleCandidate c;
    c.position(vec(o.position));
    c.width(o.width);
    c.confidence(o.confidence);
    f.obstacles().push_back(c);
  }
  for (const LinePointFeature& p : sensing.line_points) {
    msg::LinePoint c;
    c.position(vec(p.position));
    c.confidence(p.confidence);
    f.line_points().push_back(c);
  }
  return m;
}

msg::SimTruth toTruthMessage(const TickResult& tick, std::int64_t stamp_ns,
                             std::uint64_t lockstep_timeouts) {
  msg::SimTruth m;
  m.tick(tick.tick);
  m.sim_time_ns(stamp_ns);
  for (const RobotTruth& r : tick.robots) {
    msg::RobotTruth t;
    t.team(r.robot.team);
    t.robot(r.robot.id);
    msg::Pose2D pose;
    pose.x(r.pose.x);
    pose.y(r.pose.y);
    pose.theta(r.pose.theta);
    t.pose(pose);
    msg::Twist2D v;
    v.vx(r.velocity.x());
    v.vy(r.velocity.y());
    v.omega(r.velocity.z());
    t.velocity(v);
    for (int i = 0; i < 3; ++i) {
      t.wheel_commanded()[static_cast<std::size_t>(i)] = r.wheel_commanded(i);
      t.wheel_actual()[static_cast<std::size_t>(i)] = r.wheel_actual(i);
    }
    t.holds_ball(r.holds_ball);
    m.robots().push_back(t);
  }
  m.ball_position(vec(tick.ball.position));
  m.ball_velocity(vec(tick.ball.velocity));
  for (const FieldEvent& e : tick.events) {
    msg::SimEvent ev;
    ev.kind(kindOf(e.kind));
    ev.time_ns(static_cast<std::int64_t>(e.time * 1e9));
    ev.position(vec(e.position));
    const auto who = e.robot ? e.robot : e.last_touch;
    ev.team(who ? who->team : kNoTeam);
    ev.robot(who ? who->id : 0);
    ev.goal_side(static_cast<std::int8_t>(e.goal_side));
    m.events().push_back(ev);
  }
  m.lockstep_timeouts(lockstep_timeouts);
  return m;
}

}  // namespace omni::field_sim

#include "support/samples.hpp"

#include <string>

namespace omni::test {
namespace {

msg::Vec2 vec2(SampleRng& rng, double range) {
  msg::Vec2 v;
  v.x(rng.real(-range, range));
  v.y(rng.real(-range, range));
  return v;
}

msg::Pose2D pose(SampleRng& rng) {
  msg::Pose2D p;
  p.x(rng.real(-9.0, 9.0));
  p.y(rng.real(-6.0, 6.0));
  p.theta(rng.real(-3.1, 3.1));
  return p;
}

msg::BallEstimate ball(SampleRng& rng) {
  msg::BallEstimate b;
  b.valid(true);
  b.position(vec2(rng, 9.0));
  b.velocity(vec2(rng, 10.0));
  b.confidence(rng.real(0.1, 1.0));
  return b;
}

std::uint8_t robotNumber(SampleRng& rng) { return static_cast<std::uint8_t>(rng.integer(1, 8)); }
std::uint8_t teamSlot(SampleRng& rng) { return static_cast<std::uint8_t>(rng.integer(0, 1)); }
std::int64_t stamp(SampleRng& rng) { return rng.integer(1, std::int64_t{1} << 62); }
std::uint32_t counter(SampleRng& rng) {
  return static_cast<std::uint32_t>(rng.integer(1, 1 << 30));
}

}  // namespace

void fill(msg::CameraImage& m, SampleRng& rng) {
  // The size the stack's camera delivers: 640 x 480 RGB, ~0.9 MB, several SHM and UDP fragments.
  m.robot(robotNumber(rng));
  m.seq(counter(rng));
  m.stamp_ns(stamp(rng));
  m.width(640);
  m.height(480);
  m.step(640 * 3);
  m.encoding("rgb8");
  m.data().resize(std::size_t{640} * 480 * 3);
  std::uint64_t word = 0;
  for (std::size_t i = 0; i < m.data().size(); ++i) {
    if (i % 8 == 0) {
      word = rng.bits();
    }
    m.data()[i] = static_cast<std::uint8_t>(word >> (8 * (i % 8)));
  }
}

void fill(msg::VisionFeatures& m, SampleRng& rng) {
  m.robot(robotNumber(rng));
  m.seq(counter(rng));
  m.stamp_ns(stamp(rng));
  for (int i = 0; i < 3; ++i) {
    msg::BallCandidate b;
    b.position(vec2(rng, 8.0));
    b.confidence(rng.real(0.1, 1.0));
    m.balls().push_back(b);
  }
  for (int i = 0; i < 5; ++i) {
    msg::ObstacleCandidate o;
    o.position(vec2(rng, 8.0));
    o.width(rng.real(0.2, 0.6));
    o.confidence(rng.real(0.1, 1.0));
    m.obstacles().push_back(o);
  }
  // More than the 100 elements fastddsgen 2.3 assumes for an unbounded sequence's maximum size.
  for (int i = 0; i < 150; ++i) {
    msg::LinePoint p;
    p.position(vec2(rng, 8.0));
    p.confidence(rng.real(0.1, 1.0));
    m.line_points().push_back(p);
  }
}

void fill(msg::Odometry& m, SampleRng& rng) {
  m.robot(robotNumber(rng));
  m.seq(counter(rng));
  m.stamp_ns(stamp(rng));
  m.interval_ns(rng.integer(15'000'000, 25'000'000));
  for (double& w : m.wheel_speeds()) {
    w = rng.real(-1.9, 1.9);
  }
  msg::Pose2D increment;
  increment.x(rng.real(-0.05, 0.05));
  increment.y(rng.real(-0.05, 0.05));
  increment.theta(rng.real(-0.1, 0.1));
  m.increment(increment);
}

void fill(msg::RobotStatus& m, SampleRng& rng) {
  m.robot(robotNumber(rng));
  m.stamp_ns(stamp(rng));
  m.battery_voltage(rng.real(20.0, 25.0));
  m.kicker_ready(true);
  m.board_error_flags(static_cast<std::uint32_t>(rng.integer(1, 0xFFFF)));
  for (double& t : m.motor_temperatures()) {
    t = rng.real(20.0, 80.0);
  }
  m.board_temperature(rng.real(20.0, 60.0));
}

void fill(msg::DriveCommand& m, SampleRng& rng) {
  m.robot(robotNumber(rng));
  m.seq(counter(rng));
  m.stamp_ns(stamp(rng));
  m.vx(rng.real(-2.0, 2.0));
  m.vy(rng.real(-2.0, 2.0));
  m.omega(rng.real(-6.0, 6.0));
  m.kick_strength(static_cast<std::uint8_t>(rng.integer(1, msg::KICK_MAX)));
}

void fill(msg::WorldModel& m, SampleRng& rng) {
  m.team(teamSlot(rng));
  m.robot(robotNumber(rng));
  m.stamp_ns(stamp(rng));
  msg::PoseWithCovariance p;
  p.pose(pose(rng));
  for (double& c : p.covariance()) {
    c = rng.real(-0.1, 0.1);
  }
  m.pose(p);
  m.ball(ball(rng));
  for (int i = 0; i < 6; ++i) {
    msg::ObstacleEstimate o;
    o.position(vec2(rng, 9.0));
    o.velocity(vec2(rng, 3.0));
    o.radius(rng.real(0.2, 0.4));
    o.confidence(rng.real(0.1, 1.0));
    m.obstacles().push_back(o);
  }
}

void fill(msg::TeamIntent& m, SampleRng& rng) {
  m.robot(robotNumber(rng));
  m.stamp_ns(stamp(rng));
  m.role(msg::ROLE_SUPPORTER);
  m.intention(msg::INTENTION_RECEIVE);
  m.target(vec2(rng, 9.0));
}

void fill(msg::TeamMateState& m, SampleRng& rng) {
  m.team(teamSlot(rng));
  m.robot(robotNumber(rng));
  m.stamp_ns(stamp(rng));
  m.pose(pose(rng));
  m.ball(ball(rng));
  m.role(msg::ROLE_ATTACKER);
  m.intention(msg::INTENTION_SHOOT);
  m.target(vec2(rng, 9.0));
}

void fill(msg::RefereeState& m, SampleRng& rng) {
  m.stamp_ns(stamp(rng));
  m.stage(msg::STAGE_SECOND_HALF);
  m.last_command(msg::COMMAND_CORNER);
  m.command_target_team(1);
  m.score()[0] = static_cast<std::uint8_t>(rng.integer(1, 9));
  m.score()[1] = static_cast<std::uint8_t>(rng.integer(1, 9));
  m.set_piece_owner(1);
  m.set_piece(msg::COMMAND_FREEKICK);
  m.command_counter(counter(rng));
  m.command_robot(static_cast<std::uint8_t>(rng.integer(1, 99)));
  m.connected(true);
  msg::RobotPenalty p;
  p.team(1);
  p.robot(static_cast<std::uint8_t>(rng.integer(1, 99)));
  p.yellow_cards(1);
  p.red_card(true);
  p.in_repair(true);
  m.penalties().push_back(p);
}

void fill(msg::SimTick& m, SampleRng& rng) {
  // Up to 2^32 ticks (about 2.7 years of 20 ms steps), so that tick x 20 ms fits in int64 ns.
  m.tick(static_cast<std::uint64_t>(rng.integer(1, std::int64_t{1} << 32)));
  m.sim_time_ns(static_cast<std::int64_t>(m.tick()) * 20'000'000);
}

void fill(msg::Health& m, SampleRng& rng) {
  m.team(teamSlot(rng));
  m.robot(robotNumber(rng));
  m.process("robot_server");
  m.stamp_ns(stamp(rng));
  msg::CycleTimeStats stats;
  stats.cycles(static_cast<std::uint32_t>(rng.integer(40, 60)));
  stats.mean_ns(rng.integer(1'000'000, 5'000'000));
  stats.p99_ns(rng.integer(5'000'000, 15'000'000));
  stats.max_ns(rng.integer(15'000'000, 30'000'000));
  m.cycle_time(stats);
  m.dropped_messages(static_cast<std::uint64_t>(rng.integer(1, 1000)));
  m.invalid_messages(static_cast<std::uint64_t>(rng.integer(1, 1000)));
  m.last_error("serial timeout " + std::to_string(rng.integer(1, 99)));
  msg::HealthCounter c;
  c.name("nmpc_fallbacks");
  c.value(static_cast<std::uint64_t>(rng.integer(1, 1000)));
  m.counters().push_back(c);
  msg::HealthValue v;
  v.name("nmpc_solve_ms_p99");
  v.value(rng.real(0.5, 9.0));
  m.values().push_back(v);
}

void fill(msg::SimSensing& m, SampleRng& rng) {
  m.team(teamSlot(rng));
  m.robot(robotNumber(rng));
  m.tick(static_cast<std::uint64_t>(rng.integer(1, std::int64_t{1} << 32)));
  fill(m.features(), rng);
}

void fill(msg::SimBoard& m, SampleRng& rng) {
  m.team(teamSlot(rng));
  m.robot(robotNumber(rng));
  m.port("/dev/pts/" + std::to_string(rng.integer(1, 999)));
  m.goalkeeper(true);
  m.start_pose(pose(rng));
}

void fill(msg::SimTruth& m, SampleRng& rng) {
  m.tick(static_cast<std::uint64_t>(rng.integer(1, std::int64_t{1} << 32)));
  m.sim_time_ns(static_cast<std::int64_t>(m.tick()) * 20'000'000);
  for (int i = 0; i < 10; ++i) {
    msg::RobotTruth r;
    r.team(teamSlot(rng));
    r.robot(robotNumber(rng));
    r.pose(pose(rng));
    msg::Twist2D v;
    v.vx(rng.real(-2.0, 2.0));
    v.vy(rng.real(-2.0, 2.0));
    v.omega(rng.real(-5.0, 5.0));
    r.velocity(v);
    for (std::size_t w = 0; w < 3; ++w) {
      r.wheel_commanded()[w] = rng.real(-1.9, 1.9);
      r.wheel_actual()[w] = rng.real(-1.9, 1.9);
    }
    r.holds_ball(i == 3);
    m.robots().push_back(r);
  }
  m.ball_position(vec2(rng, 9.0));
  m.ball_velocity(vec2(rng, 10.0));
  msg::SimEvent e;
  e.kind(msg::SIM_EVENT_GOAL);
  e.time_ns(stamp(rng));
  e.position(vec2(rng, 9.0));
  e.team(teamSlot(rng));
  e.robot(robotNumber(rng));
  e.goal_side(1);
  m.events().push_back(e);
  m.lockstep_timeouts(static_cast<std::uint64_t>(rng.integer(1, 99)));
}

void fill(msg::ArbiterCall& m, SampleRng& rng) {
  m.seq(counter(rng));
  m.sim_time_ns(stamp(rng));
  m.command(msg::COMMAND_THROWIN);
  m.target_team(teamSlot(rng));
  m.robot(robotNumber(rng));
}

void fill(msg::SimControl& m, SampleRng& rng) {
  m.seq(counter(rng));
  m.kind(msg::SIM_CONTROL_PLACE_ROBOT);
  m.position(vec2(rng, 9.0));
  m.velocity(vec2(rng, 5.0));
  m.team(teamSlot(rng));
  m.robot(robotNumber(rng));
  m.pose(pose(rng));
}

void fill(msg::MatchReport& m, SampleRng& rng) {
  m.sim_time_ns(stamp(rng));
  m.stage(msg::STAGE_SECOND_HALF);
  m.last_command(msg::COMMAND_GOALKICK);
  m.score()[0] = static_cast<std::uint8_t>(rng.integer(1, 9));
  m.score()[1] = static_cast<std::uint8_t>(rng.integer(1, 9));
  m.shots()[0] = counter(rng);
  m.shots()[1] = counter(rng);
  m.possession()[0] = rng.real(0.1, 0.5);
  m.possession()[1] = rng.real(0.1, 0.5);
  msg::ViolationCount v;
  v.kind("ball_holding");
  v.team(teamSlot(rng));
  v.count(counter(rng));
  m.violations().push_back(v);
  m.finished(true);
}

}  // namespace omni::test

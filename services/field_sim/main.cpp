// field_sim: the simulated field. Wires the simulation (FieldSimulation), one emulated TMC200
// board per robot on a pty (BoardBridge) and the lockstep gate to the field domain.

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "dds/domains.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "field_sim/board_bridge.hpp"
#include "field_sim/field_sim_settings.hpp"
#include "field_sim/field_simulation.hpp"
#include "field_sim/lockstep_gate.hpp"
#include "field_sim/sim_control.hpp"
#include "field_sim/sim_messages.hpp"
#include "frame/cli.hpp"
#include "msg/matchPubSubTypes.h"
#include "msg/simPubSubTypes.h"
#include "msg/sim_tickPubSubTypes.h"
#include "service/health_publisher.hpp"

namespace omni {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

int run(frame::ServiceContext& ctx) {
  const field_sim::FieldSimSettings settings = field_sim::readFieldSimSettings(ctx.config);
  field_sim::FieldSimulation sim(settings.sim);
  const auto tick_ns = std::chrono::nanoseconds(static_cast<std::int64_t>(settings.sim.tick_s * 1e9));

  std::vector<std::unique_ptr<field_sim::BoardBridge>> boards;
  for (const field_sim::RobotConfig& r : settings.sim.robots) {
    boards.push_back(std::make_unique<field_sim::BoardBridge>(
        r.key, r.goalkeeper ? core::RobotGeometry::goalkeeper() : core::RobotGeometry::fieldPlayer()));
  }

  dds::ShutdownSignal shutdown;
  dds::Participant field(dds::fieldDomain());
  dds::Writer<msg::SimBoard, msg::SimBoardPubSubType> board_writer(field, dds::TopicId::SimBoards);
  dds::Writer<msg::SimSensing, msg::SimSensingPubSubType> sensing_writer(field, dds::TopicId::SimSensing);
  dds::Writer<msg::SimTruth, msg::SimTruthPubSubType> truth_writer(field, dds::TopicId::SimTruth);
  dds::Writer<msg::SimTick, msg::SimTickPubSubType> tick_writer(field, dds::TopicId::SimTick);
  service::HealthPublisher health(field, ctx);
  // sim/control (the arbiter's ball placements): taken and applied right before each step.
  dds::Reader<msg::SimControl, msg::SimControlPubSubType> control_reader(field, dds::TopicId::SimControl);
  field_sim::SimControlCounters control_counters;

  for (std::size_t i = 0; i < boards.size(); ++i) {
    const field_sim::RobotConfig& r = settings.sim.robots[i];
    msg::SimBoard b;
    b.team(r.key.team);
    b.robot(r.key.id);
    b.port(boards[i]->port());
    b.goalkeeper(r.goalkeeper);
    msg::Pose2D pose;
    pose.x(r.initial_pose.x);
    pose.y(r.initial_pose.y);
    pose.theta(r.initial_pose.theta);
    b.start_pose(pose);
    board_writer.write(b);
    ctx.log->info("robot {} board on {}", field_sim::toString(r.key), boards[i]->port());
  }

  field_sim::LockstepGate gate(sim.robotKeys(), settings.lockstep_timeout_ms);
  frame::RateLimitedLog timeouts_log(ctx.log, "lockstep: {} ticks released by timeout", std::chrono::seconds(5));
  frame::RateLimitedLog control_log(ctx.log, "sim/control: dropped {} bad placements", std::chrono::seconds(5));

  auto publish = [&](const field_sim::TickResult& tick) {
    const std::int64_t stamp = static_cast<std::int64_t>(tick.tick) * tick_ns.count();
    for (const field_sim::RobotSensing& s : tick.sensing) {
      sensing_writer.write(field_sim::toSensingMessage(s, stamp));
    }
    truth_writer.write(field_sim::toTruthMessage(tick, stamp, gate.counters().timeouts));
    msg::SimTick t;
    t.tick(tick.tick);
    t.sim_time_ns(stamp);
    tick_writer.write(t);
    ctx.clock->observe(stamp);
    health.maybePublish(stamp);
  };

  publish(sim.latest());
  while (!shutdown.requested()) {
    const std::uint64_t tick = sim.tick();
    for (auto& b : boards) b->beginTick(tick);
    const auto start = Clock::now();
    const double budget = tick == 0 ? settings.startup_timeout_ms : settings.lockstep_timeout_ms;
    std::vector<bool> offered(boards.size(), false);
    std::optional<field_sim::GateRelease> release;
    while (!release && !shutdown.requested()) {
      bool idle = true;
      for (std::size_t i = 0; i < boards.size(); ++i) {
        boards[i]->service(std::chrono::milliseconds(0));
        if (!offered[i] && boards[i]->answered()) {
          // The answer's content is read at the step; here it only opens the gate.
          field_sim::RobotCommand c;
          c.robot = boards[i]->robot();
          c.tick = tick;
          gate.offer(c);
          offered[i] = true;
          idle = false;
        }
      }
      const double waited = msSince(start);
      release = gate.tryRelease(tick == 0 && waited < budget && !gate.complete() ? 0.0 : waited);
      if (!release && idle) std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    if (!release) break;
    if (release->timed_out) {
      timeouts_log.record(static_cast<std::int64_t>(tick) * tick_ns.count(),
                          "missing " + std::to_string(release->missing.size()) + " robot(s)");
    }
    const auto cycle_start = Clock::now();
    std::vector<field_sim::RobotCommand> commands;
    for (auto& b : boards) commands.push_back(b->command(tick));
    for (const msg::SimControl& c : control_reader.takeAll()) {
      if (const auto problem = field_sim::applySimControl(sim, c, control_counters)) {
        ctx.health.count(frame::kInvalidMessages);
        control_log.record(static_cast<std::int64_t>(tick) * tick_ns.count(), *problem);
      }
    }
    const field_sim::TickResult& result = sim.step(commands);
    for (std::size_t i = 0; i < boards.size(); ++i) {
      boards[i]->finishTick(result.robots[i].wheel_actual, tick_ns);
    }
    publish(result);
    ctx.health.recordCycle(static_cast<std::int64_t>(msSince(cycle_start) * 1e6));
    if (settings.max_ticks != 0 && result.tick >= settings.max_ticks) break;
  }
  health.publish(sim.tick() * static_cast<std::uint64_t>(tick_ns.count()));
  truth_writer.waitForAcknowledgments(std::chrono::milliseconds(500));
  return 0;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  using namespace omni;
  frame::ServiceSpec spec("field_sim",
                          "the simulated field: robots, ball, obstacles, emulated TMC200 boards "
                          "on ptys, feature-level cameras; lockstep ticks on the field domain",
                          frame::ServiceScope::Field);
  spec.declare_config = field_sim::declareFieldSimKeys;
  return frame::runService(argc, argv, spec, omni::run);
}

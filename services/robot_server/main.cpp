// robot_server: the TMC200 hardware service. Wires RobotServer (robot_server.hpp) and the
// board adapter (tmc200_board.hpp) to the robot domain: robot/drive (and sim/tick in lockstep)
// in, robot/odometry and robot/status out. With --sim the board's pty and the robot's base come
// from sim/boards on the field domain.
//
// Pacing: lockstep is message-driven (a cycle per drive command, zero cycles on ticks after the
// command timeout; the callbacks only wake the main thread, which takes the samples in time
// order). Realtime runs a 50 Hz loop on the steady clock (the one place where a wall-clock timer
// is inherent) and reads the board's answers between cycles as they arrive.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "msg/drive_commandPubSubTypes.h"
#include "msg/odometryPubSubTypes.h"
#include "msg/robot_statusPubSubTypes.h"
#include "msg/simPubSubTypes.h"
#include "msg/sim_tickPubSubTypes.h"
#include "robot_server/robot_server.hpp"
#include "robot_server/robot_server_settings.hpp"
#include "robot_server/tmc200_board.hpp"
#include "service/health_publisher.hpp"

namespace omni {
namespace {

using namespace std::chrono_literals;
using Steady = std::chrono::steady_clock;
using DriveReader = dds::Reader<msg::DriveCommand, msg::DriveCommandPubSubType>;
using TickReader = dds::Reader<msg::SimTick, msg::SimTickPubSubType>;

struct Options {
  std::string port;
  bool sim = false;
};

/// Set by the DDS callbacks, waited for by the main thread.
class Wakeup {
 public:
  void notify() {
    {
      std::lock_guard lock(mutex_);
      pending_ = true;
    }
    cv_.notify_one();
  }
  bool waitFor(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    const bool woke = cv_.wait_for(lock, timeout, [this] { return pending_; });
    pending_ = false;
    return woke;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool pending_ = false;
};

/// Waits (wall clock, bounded) for this robot's entry on sim/boards, read through `field`.
std::optional<robot_server::SimBoardChoice> waitForSimBoard(frame::ServiceContext& ctx,
                                                            dds::Participant& field,
                                                            const dds::ShutdownSignal& shutdown,
                                                            std::chrono::milliseconds timeout) {
  const dds::Domain field_domain = field.domain();
  dds::Reader<msg::SimBoard, msg::SimBoardPubSubType> boards(field, dds::TopicId::SimBoards);
  const auto until = Steady::now() + timeout;
  while (!shutdown.requested()) {
    if (boards.waitForData(100ms)) {
      if (auto found = robot_server::findSimBoard(boards.takeAll(), ctx.frame.team_slot,
                                                  ctx.frame.robot)) {
        return found;
      }
    }
    if (Steady::now() >= until) {
      throw std::runtime_error(fmt::format(
          "no sim/boards entry for team {} robot {} on {} within {:g} s, {} writer(s) matched "
          "(is field_sim running with this robot, on the same OMNI_DOMAIN_OFFSET?)",
          ctx.frame.team_slot, ctx.frame.robot, dds::describe(field_domain),
          std::chrono::duration<double>(timeout).count(), boards.matchedWriters()));
    }
  }
  return std::nullopt;
}

int run(frame::ServiceContext& ctx, const Options& options) {
  dds::ShutdownSignal shutdown;
  const robot_server::RobotServerSettings settings = robot_server::readRobotServerSettings(ctx.config);
  const bool lockstep = ctx.frame.time_mode == frame::TimeMode::Lockstep;

  std::string port = options.port.empty() ? settings.device : options.port;
  core::RobotGeometry geometry = robot_server::configuredGeometry(settings);
  // The field participant lives as long as the process. A short-lived one here (gone as soon as
  // the board was found, while the rest of a match was still joining the field domain) left a
  // robot_server without sim/boards for its whole 60 s wait in 4 of about 50 3 v 3 start-ups,
  // with the writer on line (the cause inside Fast DDS 2.9 was not pinned down); none in 45
  // since it stays.
  std::optional<dds::Participant> field;
  if (options.sim) {
    field.emplace(dds::fieldDomain(), dds::ParticipantOptions{.name = "robot_server"});
    const auto board = waitForSimBoard(ctx, *field, shutdown, settings.sim_board_timeout);
    if (!board) return 0;  // shut down while waiting
    port = board->port;
    geometry = robot_server::simulatedGeometry(board->goalkeeper, settings);
    ctx.log->info("emulated board on {} ({})", port, board->goalkeeper ? "goalkeeper" : "field player");
  }

  hw::tmc200::DriverConfig driver_config;
  driver_config.geometry = geometry;
  robot_server::Tmc200Board board(port, settings.baud, driver_config,
                                  lockstep ? settings.answer_wait : 0ms);
  robot_server::RobotServer server(
      robot_server::makeRobotServerConfig(settings, ctx.frame, geometry), board, ctx.health);

  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "robot_server"});
  Wakeup wakeup;
  auto wake = [&wakeup](auto&) { wakeup.notify(); };
  DriveReader drive(robot, dds::TopicId::DriveCommand, DriveReader::DataCallback(wake));
  std::optional<TickReader> ticks;
  if (lockstep) ticks.emplace(robot, dds::TopicId::SimTick, TickReader::DataCallback(wake));
  dds::Writer<msg::Odometry, msg::OdometryPubSubType> odometry(robot, dds::TopicId::Odometry);
  dds::Writer<msg::RobotStatus, msg::RobotStatusPubSubType> status(robot, dds::TopicId::RobotStatus);
  service::HealthPublisher health(robot, ctx);

  frame::RateLimitedLog rejected_log(ctx.log, "dropped {} drive commands or ticks", 5s);
  frame::RateLimitedLog board_log(ctx.log, "motor board on " + port + ": {} problems", 5s);
  const auto publish = [&](const robot_server::RobotServerOutput& out) {
    const std::int64_t now = ctx.clock->now();
    if (out.odometry) odometry.write(*out.odometry);
    if (out.status) status.write(*out.status);
    if (out.rejected) rejected_log.record(now, *out.rejected);
    if (out.board_error) board_log.record(now, *out.board_error);
  };

  if (lockstep) {
    // The environment model dead-reckons from the odometry increments, so an increment lost
    // before its reader matched would offset the robot's pose for good: in simulation the
    // robot does not move before the odometry has a reader (or the wait gives up).
    if (!odometry.waitForMatch(5s)) ctx.log->warn("robot/odometry has no reader after 5 s; driving anyway");
    const auto wall_ns = [] {
      return std::chrono::duration_cast<std::chrono::nanoseconds>(Steady::now().time_since_epoch()).count();
    };
    while (!shutdown.requested()) {
      auto wait = std::chrono::milliseconds(20);
      if (const auto due = server.pollDeadline()) {
        wait = std::clamp(std::chrono::ceil<std::chrono::milliseconds>(std::chrono::nanoseconds(*due - wall_ns())),
                          std::chrono::milliseconds(0), wait);
      }
      if (!wakeup.waitFor(wait)) {
        publish(server.service(ctx.clock->now()));  // idle: the board's init, late answers
      }
      // Take both topics and handle them in time order, a tick before a command of its time.
      using Event = std::variant<msg::SimTick, msg::DriveCommand>;
      std::vector<Event> events;
      for (auto& t : ticks->takeAll()) events.emplace_back(std::move(t));
      for (auto& c : drive.takeAll()) events.emplace_back(std::move(c));
      const auto time_of = [](const Event& e) {
        return std::holds_alternative<msg::SimTick>(e) ? std::get<msg::SimTick>(e).sim_time_ns()
                                                       : std::get<msg::DriveCommand>(e).stamp_ns();
      };
      std::stable_sort(events.begin(), events.end(), [&](const Event& a, const Event& b) {
        return time_of(a) < time_of(b) || (time_of(a) == time_of(b) && a.index() < b.index());
      });
      for (const Event& e : events) {
        frame::CycleTimer timer(ctx.health);
        const auto out = std::holds_alternative<msg::SimTick>(e)
                             ? server.onTick(std::get<msg::SimTick>(e), wall_ns())
                             : server.onDriveCommand(std::get<msg::DriveCommand>(e), ctx.clock->now());
        // The clock follows the accepted messages forward; a valid command that arrives late
        // (older than the newest tick) is no time regression.
        if (out.accepted && time_of(e) >= ctx.clock->now()) ctx.clock->observe(time_of(e));
        publish(out);
      }
      publish(server.poll(wall_ns()));  // a tick that waited its grace without a command
      rejected_log.flush(ctx.clock->now());
      board_log.flush(ctx.clock->now());
      health.maybePublish(ctx.clock->now());
    }
  } else {
    constexpr auto kPeriod = 20ms;
    auto next = Steady::now();
    while (!shutdown.requested()) {
      for (const msg::DriveCommand& c : drive.takeAll()) publish(server.onDriveCommand(c, ctx.clock->now()));
      const auto steady_now = Steady::now();
      if (steady_now >= next) {
        {
          frame::CycleTimer timer(ctx.health);
          publish(server.onTimer(ctx.clock->now()));
        }
        next += kPeriod;
        if (next <= steady_now) next = steady_now + kPeriod;  // fell behind: no burst of cycles
      } else {
        const auto wait = std::min<std::chrono::milliseconds>(
            std::chrono::ceil<std::chrono::milliseconds>(next - steady_now), 5ms);
        if (board.portOpen()) {
          if (board.waitReadable(wait)) publish(server.service(ctx.clock->now()));
        } else {
          shutdown.waitFor(wait);
          publish(server.service(ctx.clock->now()));  // reopen attempts run on service()
        }
      }
      rejected_log.flush(ctx.clock->now());
      board_log.flush(ctx.clock->now());
      health.maybePublish(ctx.clock->now());
    }
  }
  board.close();  // SV 0 0 0, then the port closes
  health.publish(ctx.clock->now());
  return 0;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  using namespace omni;
  Options options;
  frame::ServiceSpec spec("robot_server",
                          "the TMC200 hardware service: robot/drive to the motor board, "
                          "robot/odometry and robot/status from it");
  spec.declare_config = robot_server::declareRobotServerKeys;
  spec.add_options = [&options](CLI::App& app) {
    auto* port = app.add_option("--port", options.port,
                                "serial port of the board (default: robot_server.device)");
    app.add_flag("--sim", options.sim,
                 "simulation: find the emulated board's pty and the robot's base on sim/boards "
                 "(field domain)")
        ->excludes(port);
  };
  return frame::runService(argc, argv, spec, [&options](frame::ServiceContext& ctx) {
    return run(ctx, options);
  });
}

// referee_bridge: one per team, on its base station. A TCP client of the MSL RefBox; wires
// RefereeBridge (referee_bridge.hpp) between the box's bytes and referee/state on the team
// domain, and sends the team's worldstate (WorldstateBuilder, from team/mates) to the box.
// The main thread runs the TCP client; the team/mates callback (a DDS thread) fills the
// worldstate under a mutex. The socket's reconnect delays and the worldstate rate run on the
// steady clock (the RefBox is a real-time peer); referee/state is stamped by the service clock.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "frame/logging.hpp"
#include "msg/refereePubSubTypes.h"
#include "msg/team_matePubSubTypes.h"
#include "referee_bridge/refbox_client.hpp"
#include "referee_bridge/referee_bridge.hpp"
#include "referee_bridge/referee_bridge_settings.hpp"
#include "referee_bridge/worldstate.hpp"
#include "service/health_publisher.hpp"

namespace omni {
namespace {

using namespace std::chrono_literals;
using RefereeWriter = dds::Writer<msg::RefereeState, msg::RefereeStatePubSubType>;
using MatesReader = dds::Reader<msg::TeamMateState, msg::TeamMateStatePubSubType>;

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int run(frame::ServiceContext& ctx, const std::string& refbox_flag) {
  dds::ShutdownSignal shutdown;
  const referee_bridge::RefereeBridgeConfig config =
      referee_bridge::readRefereeBridgeConfig(ctx.config, ctx.frame, refbox_flag);
  const bool json = config.bridge.protocol == referee_bridge::Protocol::Json;
  referee_bridge::RefereeBridge bridge(config.bridge, ctx.health);
  const auto lifespan = dds::topicSpec(dds::TopicId::TeamMates).qos.lifespan.value_or(1s);
  std::mutex mutex;  // guards worldstate: the mates callback runs on a DDS thread
  referee_bridge::WorldstateBuilder worldstate(
      ctx.frame.team_name, ctx.frame.team_slot,
      std::chrono::duration_cast<std::chrono::nanoseconds>(lifespan).count());

  frame::RateLimitedLog invalid_log(ctx.log, "dropped {} bad referee box messages", 5s);
  frame::RateLimitedLog mates_log(ctx.log, "dropped {} bad team mate states", 5s);
  frame::RateLimitedLog connect_log(ctx.log, "referee box unreachable ({} attempts)", 10s);
  frame::RateLimitedLog closed_log(ctx.log, "referee box connection lost ({} times)", 10s);
  frame::RateLimitedLog send_log(ctx.log, "worldstate not sent ({} times): box not reading", 10s);

  dds::Participant team(dds::teamDomain(ctx.frame.team_slot), {.name = "referee_bridge"});
  RefereeWriter referee(team, dds::TopicId::RefereeState);
  service::HealthPublisher health(team, ctx);
  const auto publish = [&](const referee_bridge::BridgeOutput& out) {
    for (const msg::RefereeState& s : out.states) referee.write(s);
    for (const std::string& p : out.problems) invalid_log.record(steadyNs(), p);
    for (const std::string& n : out.notes) ctx.log->info("{}", n);
  };
  publish(bridge.onDisconnected(ctx.clock->now()));  // not connected yet: STOP

  // Readers last: destroyed first, so no callback outlives what it uses.
  MatesReader mates(team, dds::TopicId::TeamMates, [&](MatesReader& r) {
    for (const msg::TeamMateState& m : r.takeAll()) {
      std::lock_guard lock(mutex);
      if (auto problem = worldstate.onTeamMate(m, steadyNs())) {
        ctx.health.count(frame::kInvalidMessages);
        mates_log.record(steadyNs(), *problem);
      } else if (m.stamp_ns() >= ctx.clock->now()) {
        ctx.clock->observe(m.stamp_ns());  // mates interleave by a tick: forward only
      }
    }
  });

  referee_bridge::RefboxClient client(
      config.refbox, referee_bridge::Backoff(config.reconnect_initial_ns, config.reconnect_max_ns));
  ctx.log->info("referee box {} ({}), team id {} until WELCOME", config.refbox.text(),
                json ? "json" : "legacy", config.bridge.team_id);
  const auto period =
      std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / config.worldstate_hz));
  auto next_worldstate = std::chrono::steady_clock::now();

  while (!shutdown.requested()) {
    const auto now = std::chrono::steady_clock::now();
    const auto wait = std::clamp(
        std::chrono::duration_cast<std::chrono::milliseconds>(next_worldstate - now), 0ms, 50ms);
    for (const referee_bridge::ClientEvent& e : client.poll(wait, shutdown.fd())) {
      switch (e.kind) {
        case referee_bridge::ClientEvent::Kind::Connected:
          ctx.log->info("connected to the referee box {}", config.refbox.text());
          publish(bridge.onConnected(ctx.clock->now()));
          break;
        case referee_bridge::ClientEvent::Kind::Data: {
          const referee_bridge::BridgeOutput out = bridge.onBytes(e.data, ctx.clock->now());
          publish(out);
          if (!out.reply.empty()) client.send(out.reply);
          break;
        }
        case referee_bridge::ClientEvent::Kind::Closed:
          closed_log.record(steadyNs(), e.reason);
          publish(bridge.onDisconnected(ctx.clock->now()));
          break;
        case referee_bridge::ClientEvent::Kind::ConnectFailed:
          connect_log.record(steadyNs(), config.refbox.text() + ": " + e.reason);
          break;
      }
    }
    if (std::chrono::steady_clock::now() >= next_worldstate) {
      next_worldstate = std::max(next_worldstate + period, std::chrono::steady_clock::now());
      if (json && client.connected()) {
        std::string text;
        {
          std::lock_guard lock(mutex);
          text = worldstate.text(steadyNs());
        }
        text.push_back('\0');
        if (!client.send(text)) send_log.record(steadyNs());
      }
    }
    const std::int64_t wall = steadyNs();
    invalid_log.flush(wall);
    mates_log.flush(wall);
    connect_log.flush(wall);
    closed_log.flush(wall);
    send_log.flush(wall);
    health.maybePublish(ctx.clock->now());
  }
  health.publish(ctx.clock->now());
  return 0;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  using namespace omni;
  frame::ServiceSpec spec("referee_bridge",
                          "TCP client of the MSL referee box: referee/state on the team domain, "
                          "the team's worldstate to the box",
                          frame::ServiceScope::Team);
  spec.declare_config = referee_bridge::declareRefereeBridgeKeys;
  std::string refbox_flag;
  spec.add_options = [&](CLI::App& app) {
    app.add_option(
        "--refbox", refbox_flag,
        "the referee box as HOST:PORT (default: referee_bridge.refbox, 127.0.0.1:28097)");
  };
  return frame::runService(argc, argv, spec,
                           [&](frame::ServiceContext& ctx) { return run(ctx, refbox_flag); });
}

// comm_server: the only bridge between the robot domain and the team domain. Wires CommServer
// (comm_server.hpp) to both: world/model and team/intent (robot) in, team/mates (team) out;
// team/mates and referee/state (team) in, team/mates and referee/state (robot) out.
// The DDS callbacks run the logic under one mutex (two participants, two listener threads);
// the main thread publishes health and logs the team traffic rate at debug level.

#include <chrono>
#include <cstdint>
#include <mutex>

#include <spdlog/spdlog.h>

#include "comm_server/comm_server.hpp"
#include "comm_server/comm_server_settings.hpp"
#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "msg/refereePubSubTypes.h"
#include "msg/team_matePubSubTypes.h"
#include "msg/world_modelPubSubTypes.h"
#include "service/health_publisher.hpp"

namespace omni {
namespace {

using namespace std::chrono_literals;
using WorldReader = dds::Reader<msg::WorldModel, msg::WorldModelPubSubType>;
using IntentReader = dds::Reader<msg::TeamIntent, msg::TeamIntentPubSubType>;
using MatesReader = dds::Reader<msg::TeamMateState, msg::TeamMateStatePubSubType>;
using RefereeReader = dds::Reader<msg::RefereeState, msg::RefereeStatePubSubType>;
using MatesWriter = dds::Writer<msg::TeamMateState, msg::TeamMateStatePubSubType>;
using RefereeWriter = dds::Writer<msg::RefereeState, msg::RefereeStatePubSubType>;

/// The CDR size of a sample as it goes on the wire (payload with its encapsulation header).
std::uint64_t serializedBytes(msg::TeamMateState& sample) {
  msg::TeamMateStatePubSubType type;
  return type.getSerializedSizeProvider(&sample)();
}

int run(frame::ServiceContext& ctx) {
  dds::ShutdownSignal shutdown;
  comm_server::CommServer server(comm_server::readCommServerConfig(ctx.config, ctx.frame),
                                 ctx.health);
  std::mutex mutex;  // guards server; the callbacks come from two participants' threads
  frame::RateLimitedLog invalid_log(ctx.log, "dropped {} bad messages", 5s);
  const auto note = [&](const auto& relay) {
    if (relay.rejected) invalid_log.record(ctx.clock->now(), *relay.rejected);
  };

  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "comm_server"});
  dds::Participant team(dds::teamDomain(ctx.frame.team_slot), {.name = "comm_server"});
  MatesWriter mates_to_team(team, dds::TopicId::TeamMates);
  MatesWriter mates_to_robot(robot, dds::TopicId::TeamMates);
  RefereeWriter referee_to_robot(robot, dds::TopicId::RefereeState);
  service::HealthPublisher health(robot, ctx);

  // The clock follows the own robot's stamps forward (world/model, team/intent come from two
  // threads and may interleave by a tick; that is no time regression). Team mates' and the
  // referee's stamps are relayed, not taken as this process's time.
  const auto observeForward = [&ctx](std::int64_t stamp) {
    if (stamp >= ctx.clock->now()) ctx.clock->observe(stamp);
  };

  // Readers last: they are destroyed first, so no callback outlives what it uses. The logic
  // runs under the mutex, the writes after it: a write delivers to this process's own readers
  // synchronously (the team/mates echo comes back through the mates callback on this thread).
  IntentReader intents(robot, dds::TopicId::TeamIntent, [&](IntentReader& r) {
    for (const msg::TeamIntent& m : r.takeAll()) {
      std::lock_guard lock(mutex);
      const auto out = server.onTeamIntent(m);
      if (out.message) observeForward(m.stamp_ns());
      note(out);
    }
  });
  WorldReader world(robot, dds::TopicId::WorldModel, [&](WorldReader& r) {
    for (const msg::WorldModel& m : r.takeAll()) {
      comm_server::Relay<msg::TeamMateState> out;
      {
        std::lock_guard lock(mutex);
        out = server.onWorldModel(m);
        if (!out.rejected) observeForward(m.stamp_ns());
        note(out);
      }
      if (!out.message) continue;
      mates_to_team.write(*out.message);
      const std::uint64_t bytes = serializedBytes(*out.message);
      std::lock_guard lock(mutex);
      server.recordTeamTx(bytes, ctx.clock->now());
    }
  });
  MatesReader mates(team, dds::TopicId::TeamMates, [&](MatesReader& r) {
    for (const msg::TeamMateState& m : r.takeAll()) {
      comm_server::Relay<msg::TeamMateState> out;
      {
        std::lock_guard lock(mutex);
        out = server.onTeamMate(m);
        note(out);
      }
      if (out.message) mates_to_robot.write(*out.message);
    }
  });
  RefereeReader referee(team, dds::TopicId::RefereeState, [&](RefereeReader& r) {
    for (const msg::RefereeState& m : r.takeAll()) {
      comm_server::Relay<msg::RefereeState> out;
      {
        std::lock_guard lock(mutex);
        out = server.onRefereeState(m);
        note(out);
      }
      if (out.message) referee_to_robot.write(*out.message);
    }
  });

  while (!shutdown.waitFor(100ms)) {
    const std::int64_t now = ctx.clock->now();
    {
      std::lock_guard lock(mutex);
      if (const auto rate = server.takeTxRate(now)) {
        ctx.log->debug("team traffic: {:.0f} B/s ({} samples, {} bytes)", rate->bytes_per_second,
                       rate->samples, rate->bytes);
      }
    }
    invalid_log.flush(now);
    health.maybePublish(now);
  }
  health.publish(ctx.clock->now());
  return 0;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  using namespace omni;
  frame::ServiceSpec spec("comm_server",
                          "the bridge between the robot and its team: own state to team/mates, "
                          "team mates and the referee state into the robot domain");
  spec.declare_config = comm_server::declareCommServerKeys;
  return frame::runService(argc, argv, spec, omni::run);
}

// tactics: world/model → robot/drive + team/intent on the robot domain (wiring only; the logic
// is Tactics in path mode, play::Player in play mode). Each world model is answered in the
// reader's callback, under one mutex, and the drive command written at once. In play mode
// referee/state and team/mates (robot domain, relayed by comm_server) are read too and handed
// to the Player as they arrive; their stamps are another process's (the referee bridge is a
// wall-clock peer) and are not observed as this service's time. The main thread publishes
// health about once per second of the service's clock and flushes the rate-limited log.

#include <spdlog/spdlog.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "msg/drive_commandPubSubTypes.h"
#include "msg/refereePubSubTypes.h"
#include "msg/team_matePubSubTypes.h"
#include "msg/world_modelPubSubTypes.h"
#include "service/health_publisher.hpp"
#include "service/service_loop.hpp"
#include "tactics/play/player.hpp"
#include "tactics/nmpc_stats.hpp"
#include "tactics/tactics.hpp"
#include "tactics/tactics_config.hpp"

namespace omni {
namespace {

using WorldReader = dds::Reader<msg::WorldModel, msg::WorldModelPubSubType>;
using RefereeReader = dds::Reader<msg::RefereeState, msg::RefereeStatePubSubType>;
using MatesReader = dds::Reader<msg::TeamMateState, msg::TeamMateStatePubSubType>;

int run(frame::ServiceContext& ctx) {
  const bool play_mode = tactics::modeFromConfig(ctx.config) == tactics::TacticsMode::kPlay;
  tactics::TacticsParams params = tactics::paramsFromConfig(ctx.config, ctx.frame);
  std::optional<tactics::play::Player> player;
  if (play_mode) player.emplace(tactics::playParamsFromConfig(ctx.config, ctx.frame), ctx.health);
  dds::ShutdownSignal shutdown;
  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "tactics"});
  dds::Writer<msg::DriveCommand, msg::DriveCommandPubSubType> drive_out(robot,
                                                                        dds::TopicId::DriveCommand);
  dds::Writer<msg::TeamIntent, msg::TeamIntentPubSubType> intent_out(robot,
                                                                     dds::TopicId::TeamIntent);
  service::HealthPublisher health(robot, ctx);
  tactics::Tactics tactics(std::move(params), ctx.health);
  frame::RateLimitedLog rejected(ctx.log, "dropped {} inputs", std::chrono::seconds(5));
  std::mutex mutex;

  // Readers last: they are destroyed first, so no callback outlives what it uses.
  std::optional<RefereeReader> referee_in;
  std::optional<MatesReader> mates_in;
  if (player) {
    referee_in.emplace(robot, dds::TopicId::RefereeState, [&](RefereeReader& reader) {
      const std::lock_guard lock(mutex);
      while (auto state = reader.take()) {
        if (auto bad = player->updateReferee(*state)) rejected.record(ctx.clock->now(), *bad);
      }
    });
    mates_in.emplace(robot, dds::TopicId::TeamMates, [&](MatesReader& reader) {
      const std::lock_guard lock(mutex);
      while (auto mate = reader.take()) {
        if (auto bad = player->updateMate(*mate)) rejected.record(ctx.clock->now(), *bad);
      }
    });
  }
  WorldReader world_in(robot, dds::TopicId::WorldModel, [&](WorldReader& reader) {
    const std::lock_guard lock(mutex);
    while (auto world = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      ctx.clock->observe(world->stamp_ns());
      if (player) {
        const tactics::play::PlayerOutput out = player->step(*world);
        if (out.drive) drive_out.write(*out.drive);
        if (out.intent) intent_out.write(*out.intent);
        for (const std::string& why : out.rejected) rejected.record(ctx.clock->now(), why);
        continue;
      }
      const tactics::TacticsOutput out = tactics.step(*world);
      if (out.drive) drive_out.write(*out.drive);
      if (out.intent) intent_out.write(*out.intent);
      if (out.rejected) rejected.record(ctx.clock->now(), *out.rejected);
    }
  });

  const int status = service::runUntilShutdown(shutdown, mutex, ctx, health, rejected);
  // The NMPC's solve statistics for omni-experiment (tactics.nmpc_stats_file).
  if (const auto file = tactics::nmpcStatsFileFromConfig(ctx.config); file && tactics.nmpc()) {
    const std::lock_guard lock(mutex);
    if (!tactics::writeNmpcStats(*tactics.nmpc(), *file)) {
      ctx.log->error("cannot write tactics.nmpc_stats_file '{}'", *file);
    }
  }
  return status;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  omni::frame::ServiceSpec spec("tactics", "behaviours and motion control: path following (ch. 4) or play (ch. 2.2.3, 7)");
  spec.declare_config = omni::tactics::declareConfig;
  return omni::frame::runService(argc, argv, spec, omni::run);
}

// tactics: world/model → robot/drive + team/intent on the robot domain (wiring only; the logic
// is Tactics). Each world model is answered in the reader's callback, under one mutex, and the
// drive command written at once. referee/state and team/mates are not read yet (no behaviour
// uses them). The main thread publishes health about once per second of the service's clock
// and flushes the rate-limited log.

#include <chrono>
#include <mutex>
#include <utility>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "msg/drive_commandPubSubTypes.h"
#include "msg/team_matePubSubTypes.h"
#include "msg/world_modelPubSubTypes.h"
#include "service/health_publisher.hpp"
#include "service/service_loop.hpp"
#include "tactics/tactics.hpp"
#include "tactics/tactics_config.hpp"

namespace omni {
namespace {

using WorldReader = dds::Reader<msg::WorldModel, msg::WorldModelPubSubType>;

int run(frame::ServiceContext& ctx) {
  tactics::TacticsParams params = tactics::paramsFromConfig(ctx.config, ctx.frame);
  dds::ShutdownSignal shutdown;
  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "tactics"});
  dds::Writer<msg::DriveCommand, msg::DriveCommandPubSubType> drive_out(robot,
                                                                        dds::TopicId::DriveCommand);
  dds::Writer<msg::TeamIntent, msg::TeamIntentPubSubType> intent_out(robot,
                                                                     dds::TopicId::TeamIntent);
  service::HealthPublisher health(robot, ctx);
  tactics::Tactics tactics(std::move(params), ctx.health);
  frame::RateLimitedLog rejected(ctx.log, "dropped {} world models", std::chrono::seconds(5));
  std::mutex mutex;

  WorldReader world_in(robot, dds::TopicId::WorldModel, [&](WorldReader& reader) {
    const std::lock_guard lock(mutex);
    while (auto world = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      ctx.clock->observe(world->stamp_ns());
      const tactics::TacticsOutput out = tactics.step(*world);
      if (out.drive) drive_out.write(*out.drive);
      if (out.intent) intent_out.write(*out.intent);
      if (out.rejected) rejected.record(ctx.clock->now(), *out.rejected);
    }
  });

  return service::runUntilShutdown(shutdown, mutex, ctx, health, rejected);
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  omni::frame::ServiceSpec spec("tactics", "behaviours and motion control: path following (ch. 4)");
  spec.declare_config = omni::tactics::declareConfig;
  return omni::frame::runService(argc, argv, spec, omni::run);
}

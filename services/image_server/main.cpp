// image_server --sim: sim/sensing + sim/tick on the field domain → camera/sim_features +
// sim/tick on the robot domain (wiring only; the logic, including the publishing order, is
// ImageServer). Both readers' callbacks run ImageServer under one mutex and publish the frames
// it returns in order, each frame's features before its tick. The main thread publishes health
// (robot domain) about once per second of the service's clock and flushes the rate-limited log.

#include <CLI/CLI.hpp>
#include <chrono>
#include <mutex>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "image_server/image_server.hpp"
#include "image_server/image_server_config.hpp"
#include "msg/simPubSubTypes.h"
#include "msg/sim_tickPubSubTypes.h"
#include "msg/vision_featuresPubSubTypes.h"
#include "service/health_publisher.hpp"
#include "service/service_loop.hpp"

namespace omni {
namespace {

using SensingReader = dds::Reader<msg::SimSensing, msg::SimSensingPubSubType>;
using TickReader = dds::Reader<msg::SimTick, msg::SimTickPubSubType>;

int run(frame::ServiceContext& ctx) {
  image_server::ImageServerParams params = image_server::paramsFromConfig(ctx.config, ctx.frame);
  if (ctx.frame.time_mode == frame::TimeMode::Realtime) {
    params.camera_clock = [&ctx] { return ctx.clock->now(); };
  }
  dds::ShutdownSignal shutdown;
  dds::Participant field(dds::fieldDomain(), {.name = "image_server"});
  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "image_server"});
  dds::Writer<msg::VisionFeatures, msg::VisionFeaturesPubSubType> features_out(
      robot, dds::TopicId::CameraSimFeatures);
  dds::Writer<msg::SimTick, msg::SimTickPubSubType> tick_out(robot, dds::TopicId::SimTick);
  service::HealthPublisher health(robot, ctx);
  image_server::ImageServer server(params, ctx.health);
  frame::RateLimitedLog rejected(ctx.log, "dropped {} simulator samples", std::chrono::seconds(5));
  std::mutex mutex;

  const auto publish = [&](const image_server::ImageServerResult& result) {
    if (result.rejected) rejected.record(ctx.clock->now(), *result.rejected);
    for (const image_server::RelayedFrame& relayed : result.frames) {
      if (relayed.features) features_out.write(*relayed.features);
      tick_out.write(relayed.tick);
    }
  };
  SensingReader sensing_in(field, dds::TopicId::SimSensing, [&](SensingReader& reader) {
    const std::lock_guard lock(mutex);
    while (auto sensing = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      publish(server.onSensing(*sensing));
    }
  });
  TickReader tick_in(field, dds::TopicId::SimTick, [&](TickReader& reader) {
    const std::lock_guard lock(mutex);
    while (auto tick = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      ctx.clock->observe(tick->sim_time_ns());
      publish(server.onTick(*tick));
    }
  });

  return service::runUntilShutdown(shutdown, mutex, ctx, health, rejected);
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  omni::frame::ServiceSpec spec("image_server",
                                "camera boundary; --sim relays the simulator's camera");
  spec.declare_config = omni::image_server::declareConfig;
  bool sim = false;
  spec.add_options = [&sim](CLI::App& app) {
    app.add_flag("--sim", sim, "use the simulator's camera (same as image_server.source=sim)");
  };
  return omni::frame::runService(argc, argv, spec, omni::run);
}

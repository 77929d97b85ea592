// environment_model: vision/features + robot/odometry → world/model on the robot domain
// (wiring only; the logic is EnvironmentModel). Both readers' callbacks run the model under one
// mutex; every vision frame yields one world model, written at once. The service's clock
// observes the frame stamps only: the world models are stamped from them, and the odometry of
// a tick arrives after that tick's frame (and may be older than the newest frame), which a
// lockstep clock observing both streams would count as time regressions. The main thread
// publishes health about once per second of the service's clock and flushes the rate-limited
// log.

#include <chrono>
#include <mutex>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "environment_model/environment_model.hpp"
#include "environment_model/environment_model_config.hpp"
#include "frame/cli.hpp"
#include "msg/odometryPubSubTypes.h"
#include "msg/vision_featuresPubSubTypes.h"
#include "msg/world_modelPubSubTypes.h"
#include "service/health_publisher.hpp"
#include "service/service_loop.hpp"

namespace omni {
namespace {

using FeaturesReader = dds::Reader<msg::VisionFeatures, msg::VisionFeaturesPubSubType>;
using OdometryReader = dds::Reader<msg::Odometry, msg::OdometryPubSubType>;

int run(frame::ServiceContext& ctx) {
  const environment_model::EnvironmentModelParams params =
      environment_model::paramsFromConfig(ctx.config, ctx.frame);
  dds::ShutdownSignal shutdown;
  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "environment_model"});
  dds::Writer<msg::WorldModel, msg::WorldModelPubSubType> world_out(robot,
                                                                    dds::TopicId::WorldModel);
  service::HealthPublisher health(robot, ctx);
  environment_model::EnvironmentModel model(params, ctx.health);
  frame::RateLimitedLog rejected(ctx.log, "dropped {} inputs", std::chrono::seconds(5));
  std::mutex mutex;

  const auto handle = [&](const environment_model::EnvironmentModelResult& result) {
    if (result.rejected) rejected.record(ctx.clock->now(), *result.rejected);
    if (result.world) world_out.write(*result.world);
  };
  FeaturesReader features_in(robot, dds::TopicId::VisionFeatures, [&](FeaturesReader& reader) {
    const std::lock_guard lock(mutex);
    while (auto features = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      ctx.clock->observe(features->stamp_ns());
      handle(model.step(*features));
    }
  });
  OdometryReader odometry_in(robot, dds::TopicId::Odometry, [&](OdometryReader& reader) {
    const std::lock_guard lock(mutex);
    while (auto odometry = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      handle(model.step(*odometry));
    }
  });

  return service::runUntilShutdown(shutdown, mutex, ctx, health, rejected);
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  omni::frame::ServiceSpec spec(
      "environment_model", "own pose by odometry, ball tracking (H-infinity or Kalman), obstacles");
  spec.declare_config = omni::environment_model::declareConfig;
  return omni::frame::runService(argc, argv, spec, omni::run);
}

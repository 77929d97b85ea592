// image_processor: camera/sim_features → vision/features on the robot domain (wiring only; the
// logic is ImageProcessor). Frames are processed in the reader's callback, under one mutex;
// the main thread publishes health about once per second of the service's clock and flushes
// the rate-limited log.

#include <chrono>
#include <mutex>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "image_processor/image_processor.hpp"
#include "image_processor/image_processor_config.hpp"
#include "msg/vision_featuresPubSubTypes.h"
#include "service/health_publisher.hpp"
#include "service/service_loop.hpp"

namespace omni {
namespace {

using Features = dds::Reader<msg::VisionFeatures, msg::VisionFeaturesPubSubType>;

int run(frame::ServiceContext& ctx) {
  const image_processor::ImageProcessorParams params =
      image_processor::paramsFromConfig(ctx.config, ctx.frame);
  dds::ShutdownSignal shutdown;
  dds::Participant robot(dds::robotDomain(ctx.frame.team_slot, ctx.frame.robot),
                         {.name = "image_processor"});
  dds::Writer<msg::VisionFeatures, msg::VisionFeaturesPubSubType> features_out(
      robot, dds::TopicId::VisionFeatures);
  service::HealthPublisher health(robot, ctx);
  image_processor::ImageProcessor processor(params, ctx.health);
  frame::RateLimitedLog rejected(ctx.log, "dropped {} camera frames", std::chrono::seconds(5));
  std::mutex mutex;

  Features features_in(robot, dds::TopicId::CameraSimFeatures, [&](Features& reader) {
    const std::lock_guard lock(mutex);
    while (auto frame_in = reader.take()) {
      const frame::CycleTimer timer(ctx.health);
      ctx.clock->observe(frame_in->stamp_ns());
      const auto result = processor.step(*frame_in);
      if (result.rejected) rejected.record(ctx.clock->now(), *result.rejected);
      if (result.features) features_out.write(*result.features);
    }
  });

  return service::runUntilShutdown(shutdown, mutex, ctx, health, rejected);
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  omni::frame::ServiceSpec spec("image_processor",
                                "vision: camera/sim_features (simulation) to vision/features");
  spec.declare_config = omni::image_processor::declareConfig;
  return omni::frame::runService(argc, argv, spec, omni::run);
}

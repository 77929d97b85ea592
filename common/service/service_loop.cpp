#include "service/service_loop.hpp"

#include <chrono>

namespace omni::service {

int runUntilShutdown(dds::ShutdownSignal& shutdown, std::mutex& mutex, frame::ServiceContext& ctx,
                     HealthPublisher& health, frame::RateLimitedLog& log) {
  while (!shutdown.waitFor(std::chrono::milliseconds(100))) {
    const std::lock_guard lock(mutex);
    log.flush(ctx.clock->now());
    health.maybePublish(ctx.clock->now());
  }
  const std::lock_guard lock(mutex);
  health.publish(ctx.clock->now());
  return 0;
}

}  // namespace omni::service

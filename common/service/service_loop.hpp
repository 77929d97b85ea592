#pragma once
// The main thread of a message-driven service: its work happens in the DDS callbacks, under
// one mutex; the main thread only keeps the periodic duties until SIGINT/SIGTERM.

#include <mutex>

#include "dds/shutdown.hpp"
#include "frame/cli.hpp"
#include "frame/logging.hpp"
#include "service/health_publisher.hpp"

namespace omni::service {

/// Every 100 ms (wall): flushes the rate-limited log and publishes health when due, both under
/// `mutex` and at the service's clock; on shutdown, one last health report. Returns 0.
int runUntilShutdown(dds::ShutdownSignal& shutdown, std::mutex& mutex, frame::ServiceContext& ctx,
                     HealthPublisher& health, frame::RateLimitedLog& log);

}  // namespace omni::service

#pragma once
// Publishes a service's HealthStats as system/health (idl/health.idl) about once per second of
// the service's own clock (simulated time in lockstep), and once more on shutdown.

#include <cstdint>
#include <optional>

#include "dds/typed.hpp"
#include "frame/cli.hpp"
#include "msg/healthPubSubTypes.h"

namespace omni::service {

/// The snapshot as the IDL message.
msg::Health toHealthMessage(const frame::HealthSnapshot& snapshot, int team, int robot);

class HealthPublisher {
 public:
  static constexpr std::int64_t kPeriodNs = 1'000'000'000;

  /// Writes on `participant`'s domain; identity and statistics come from `context`.
  HealthPublisher(const dds::Participant& participant, frame::ServiceContext& context);

  /// Publishes when a period has passed since the last report (or on the first call).
  void maybePublish(std::int64_t now_ns);
  /// Publishes unconditionally.
  void publish(std::int64_t now_ns);

 private:
  frame::ServiceContext& context_;
  dds::Writer<msg::Health, msg::HealthPubSubType> writer_;
  std::optional<std::int64_t> last_ns_;
};

}  // namespace omni::service

#include "service/health_publisher.hpp"

#include "frame/health_stats.hpp"

namespace omni::service {

msg::Health toHealthMessage(const frame::HealthSnapshot& snapshot, int team, int robot) {
  msg::Health m;
  m.team(static_cast<std::uint8_t>(team));
  m.robot(static_cast<std::uint8_t>(robot));
  m.process(snapshot.process);
  m.stamp_ns(snapshot.stamp_ns);
  msg::CycleTimeStats stats;
  stats.cycles(static_cast<std::uint32_t>(snapshot.cycle.cycles));
  stats.mean_ns(static_cast<std::int64_t>(snapshot.cycle.mean_ns));
  stats.p99_ns(snapshot.cycle.p99_ns);
  stats.max_ns(snapshot.cycle.max_ns);
  m.cycle_time(stats);
  m.dropped_messages(snapshot.counter(frame::kDroppedMessages));
  m.invalid_messages(snapshot.counter(frame::kInvalidMessages));
  if (snapshot.last_error) m.last_error(snapshot.last_error->message);
  for (const auto& [name, value] : snapshot.counters) {
    msg::HealthCounter c;
    c.name(name);
    c.value(value);
    m.counters().push_back(c);
  }
  for (const auto& [name, value] : snapshot.values) {
    msg::HealthValue v;
    v.name(name);
    v.value(value);
    m.values().push_back(v);
  }
  return m;
}

HealthPublisher::HealthPublisher(const dds::Participant& participant,
                                 frame::ServiceContext& context)
    : context_(context), writer_(participant, dds::TopicId::Health) {}

void HealthPublisher::maybePublish(std::int64_t now_ns) {
  if (last_ns_ && now_ns - *last_ns_ < kPeriodNs && now_ns >= *last_ns_) return;
  publish(now_ns);
}

void HealthPublisher::publish(std::int64_t now_ns) {
  last_ns_ = now_ns;
  writer_.write(toHealthMessage(context_.health.snapshot(now_ns), context_.frame.team_slot,
                                context_.frame.robot));
}

}  // namespace omni::service

#include "dds/qos.hpp"

#include <fastdds/rtps/common/Time_t.h>

namespace omni::dds {
namespace fdds = eprosima::fastdds::dds;
namespace {

std::string_view toString(Reliability r) {
  return r == Reliability::Reliable ? "reliable" : "best effort";
}
std::string_view toString(Durability d) {
  return d == Durability::TransientLocal ? "transient local" : "volatile";
}

std::string describeDuration(const std::optional<std::chrono::milliseconds>& d) {
  return d ? std::to_string(d->count()) + " ms" : "infinite";
}

std::string describeDuration(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) {
    return "infinite";
  }
  return std::to_string(d.seconds) + " s + " + std::to_string(d.nanosec) + " ns";
}

bool sameDuration(const std::optional<std::chrono::milliseconds>& table,
                  const eprosima::fastrtps::Duration_t& qos) {
  if (!table) {
    return qos == eprosima::fastrtps::c_TimeInfinite;
  }
  if (qos == eprosima::fastrtps::c_TimeInfinite) {
    return false;
  }
  return std::chrono::nanoseconds(qos.to_ns()) == std::chrono::nanoseconds(*table);
}

// The policies both entity kinds share; Q is DataWriterQos or DataReaderQos.
template <class Q>
std::vector<std::string> compare(const TopicSpec& spec, const Q& qos) {
  std::vector<std::string> out;
  const std::string topic(spec.name);
  const Reliability reliability = qos.reliability().kind == fdds::RELIABLE_RELIABILITY_QOS
                                      ? Reliability::Reliable
                                      : Reliability::BestEffort;
  if (reliability != spec.qos.reliability) {
    out.push_back(topic + ": reliability is " + std::string(toString(reliability)) +
                  ", the table says " + std::string(toString(spec.qos.reliability)));
  }
  const auto durability_kind = qos.durability().kind;
  if (durability_kind != fdds::VOLATILE_DURABILITY_QOS &&
      durability_kind != fdds::TRANSIENT_LOCAL_DURABILITY_QOS) {
    out.push_back(topic + ": durability is neither volatile nor transient local");
  } else {
    const Durability durability = durability_kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                      ? Durability::TransientLocal
                                      : Durability::Volatile;
    if (durability != spec.qos.durability) {
      out.push_back(topic + ": durability is " + std::string(toString(durability)) +
                    ", the table says " + std::string(toString(spec.qos.durability)));
    }
  }
  if (qos.history().kind != fdds::KEEP_LAST_HISTORY_QOS) {
    out.push_back(topic + ": history is keep all, the table says keep last");
  } else if (qos.history().depth != spec.qos.history_depth) {
    out.push_back(topic + ": history depth is " + std::to_string(qos.history().depth) +
                  ", the table says " + std::to_string(spec.qos.history_depth));
  }
  if (!sameDuration(spec.qos.deadline, qos.deadline().period)) {
    out.push_back(topic + ": deadline is " + describeDuration(qos.deadline().period) +
                  ", the table says " + describeDuration(spec.qos.deadline));
  }
  if (!sameDuration(spec.qos.lifespan, qos.lifespan().duration)) {
    out.push_back(topic + ": lifespan is " + describeDuration(qos.lifespan().duration) +
                  ", the table says " + describeDuration(spec.qos.lifespan));
  }
  if (qos.data_sharing().kind() != fdds::OFF) {
    out.push_back(topic + ": data sharing is not off (see deploy/dds/omniteam_profiles.xml)");
  }
  return out;
}

}  // namespace

std::vector<std::string> qosMismatches(const TopicSpec& spec, const fdds::DataWriterQos& qos) {
  return compare(spec, qos);
}

std::vector<std::string> qosMismatches(const TopicSpec& spec, const fdds::DataReaderQos& qos) {
  return compare(spec, qos);
}

}  // namespace omni::dds

#pragma once
// The DDS side of omni-topic's subcommands: each joins one domain, runs until it is done or
// SIGINT/SIGTERM arrives, and returns the process's exit code (0: done or interrupted).

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

#include "dds/domains.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"
#include "message_json.hpp"

namespace omni::tools::topic {

/// The name omni-topic's participants announce (seen by other tools' listings).
inline constexpr const char* kParticipantName = "omni-topic";

/// `list`: waits `discovery` (or until shutdown), then prints the topics and the participants
/// seen on `domain` under `heading`, as text or as one JSON object.
int runList(const dds::Domain& domain, const std::string& heading,
            std::chrono::milliseconds discovery, bool json, dds::ShutdownSignal& shutdown);

/// `echo`: prints each sample of `topic` as one JSON line, until `count` samples (if given) or
/// shutdown.
int runEcho(const dds::Domain& domain, const dds::TopicSpec& topic,
            std::optional<std::size_t> count, const JsonOptions& options,
            dds::ShutdownSignal& shutdown);

/// `hz`: prints the receive-rate statistics of `topic` over the last `window` every second,
/// until shutdown.
int runHz(const dds::Domain& domain, const dds::TopicSpec& topic, std::chrono::nanoseconds window,
          dds::ShutdownSignal& shutdown);

}  // namespace omni::tools::topic

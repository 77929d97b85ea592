#include "commands.hpp"

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <cstdio>
#include <exception>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dds/participant.hpp"
#include "dds/topic_types.hpp"
#include "dds/typed.hpp"
#include "discovery_graph.hpp"
#include "rate_stats.hpp"

namespace omni::tools::topic {
namespace {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

template <class T>
std::string text(const T& guid_or_prefix) {
  std::ostringstream out;
  out << guid_or_prefix;
  return out.str();
}

// Discovery events into the graph; Fast DDS calls it on its own threads.
class GraphListener : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant* /*participant*/,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    const std::string prefix = text(info.info.m_guid.guidPrefix);
    const std::lock_guard<std::mutex> lock(mutex_);
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT:
        graph_.participantDiscovered(prefix, info.info.m_participantName.to_string());
        break;
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
        graph_.participantRemoved(prefix);
        break;
      default:
        break;
    }
  }

  void on_publisher_discovery(fdds::DomainParticipant* /*participant*/,
                              rtps::WriterDiscoveryInfo&& info) override {
    endpoint(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(),
             true, info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER);
  }

  void on_subscriber_discovery(fdds::DomainParticipant* /*participant*/,
                               rtps::ReaderDiscoveryInfo&& info) override {
    endpoint(info.info.guid(), info.info.topicName().to_string(), info.info.typeName().to_string(),
             false, info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER);
  }

  DiscoveryGraph snapshot() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return graph_;
  }

 private:
  void endpoint(const rtps::GUID_t& guid, const std::string& topic, const std::string& type,
                bool is_writer, bool removed) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (removed) {
      graph_.endpointRemoved(text(guid));
    } else {
      graph_.endpointDiscovered(text(guid), text(guid.guidPrefix), topic, type, is_writer);
    }
  }

  mutable std::mutex mutex_;
  DiscoveryGraph graph_;
};

// A bare participant with the stack's profile for the domain and the listener from its creation
// on (omni::dds::Participant takes no listener, and a listener set later misses the first
// announcements). It has no endpoints of its own.
class ListeningParticipant {
 public:
  ListeningParticipant(const dds::Domain& domain, fdds::DomainParticipantListener& listener) {
    const std::string file = dds::resolveProfilesFile().string();
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (factory->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("Fast DDS could not load the DDS profiles file " + file);
    }
    const std::string profile(dds::participantProfile(domain.kind));
    fdds::DomainParticipantQos qos;
    if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("participant profile \"" + profile + "\" is missing in " + file);
    }
    qos.name(kParticipantName);
    participant_ = factory->create_participant(domain.id, qos, &listener, fdds::StatusMask::none());
    if (participant_ == nullptr) {
      throw std::runtime_error("Fast DDS refused a participant on " + dds::describe(domain));
    }
  }
  ~ListeningParticipant() {
    participant_->set_listener(nullptr);
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  ListeningParticipant(const ListeningParticipant&) = delete;
  ListeningParticipant& operator=(const ListeningParticipant&) = delete;

  std::string guidPrefix() const { return text(participant_->guid().guidPrefix); }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
};

// One line to stdout, flushed (a pipe into jq or grep sees each sample at once); false when
// stdout is gone (e.g. `| head -n 1` ended; main ignores SIGPIPE so that the tool can end
// cleanly then, instead of dying and leaving its shared-memory segments in /dev/shm).
bool printLine(const std::string& line) {
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fputc('\n', stdout);
  return std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
}

std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

int runList(const dds::Domain& domain, const std::string& heading,
            std::chrono::milliseconds discovery, bool json, dds::ShutdownSignal& shutdown) {
  GraphListener listener;
  DiscoveryGraph graph;
  {
    ListeningParticipant participant(domain, listener);
    shutdown.waitFor(discovery);
    graph = listener.snapshot();
    // Fast DDS may announce the local participant to its own listener.
    graph.participantRemoved(participant.guidPrefix());
  }
  if (json) {
    printLine(listingJson(graph, heading).dump(-1, ' ', false, Json::error_handler_t::replace));
  } else {
    std::fputs(formatListing(graph, heading).c_str(), stdout);
    std::fflush(stdout);
  }
  return 0;
}

int runEcho(const dds::Domain& domain, const dds::TopicSpec& topic,
            std::optional<std::size_t> count, const JsonOptions& options,
            dds::ShutdownSignal& shutdown) {
  dds::Participant participant(domain, {.name = kParticipantName});
  std::mutex mutex;
  std::size_t printed = 0;
  dds::visitTopic(topic.id, [&]<class T, class PubSubT>() {
    dds::Reader<T, PubSubT> reader(participant, topic.id, [&](dds::Reader<T, PubSubT>& r) {
      for (const T& sample : r.takeAll()) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (count && printed >= *count) {
          continue;  // taken all the same, so that the reader's history stays empty
        }
        try {
          // Strings from another process may hold invalid UTF-8: shown with U+FFFD.
          if (!printLine(
                  toJson(sample, options).dump(-1, ' ', false, Json::error_handler_t::replace))) {
            shutdown.request();
          }
        } catch (const std::exception& e) {
          std::fprintf(stderr, "omni-topic: a sample of %s could not be shown: %s\n",
                       std::string(topic.name).c_str(), e.what());
        }
        ++printed;
        if (count && printed >= *count) {
          shutdown.request();
        }
      }
    });
    shutdown.wait();
  });
  return 0;
}

int runHz(const dds::Domain& domain, const dds::TopicSpec& topic, std::chrono::nanoseconds window,
          dds::ShutdownSignal& shutdown) {
  dds::Participant participant(domain, {.name = kParticipantName});
  std::mutex mutex;
  RateStats stats(window.count());
  bool seen_any = false;
  dds::visitTopic(topic.id, [&]<class T, class PubSubT>() {
    dds::Reader<T, PubSubT> reader(participant, topic.id, [&](dds::Reader<T, PubSubT>& r) {
      // The arrival time is taken per sample; one callback may bring several.
      while (r.take()) {
        const std::lock_guard<std::mutex> lock(mutex);
        stats.add(steadyNowNs());
        seen_any = true;
      }
    });
    // One report a second, on the steady clock (the receive rate is a wall-clock quantity).
    auto next = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (!shutdown.waitFor(next - std::chrono::steady_clock::now())) {
      next += std::chrono::seconds(1);
      const std::lock_guard<std::mutex> lock(mutex);
      if (!seen_any) {
        continue;
      }
      if (!stats.hasNewSamples()) {
        stats.report(steadyNowNs());
        if (!printLine("no new messages")) {
          shutdown.request();
        }
        continue;
      }
      if (const auto report = stats.report(steadyNowNs())) {
        if (!printLine(formatReport(*report))) {
          shutdown.request();
        }
      }
    }
  });
  return 0;
}

}  // namespace omni::tools::topic

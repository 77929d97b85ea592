#include "discovery_graph.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <tuple>

#include "dds/topics.hpp"

namespace omni::tools::topic {
namespace {

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) {
    out += (out.empty() ? "" : ", ") + item;
  }
  return out;
}

std::size_t widest(const std::vector<std::string>& items) {
  std::size_t width = 0;
  for (const std::string& item : items) {
    width = std::max(width, item.size());
  }
  return width;
}

std::string padded(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 0, ' ');
}

}  // namespace

void DiscoveryGraph::participantDiscovered(const std::string& guid_prefix,
                                           const std::string& name) {
  participants_[guid_prefix] = name;
}

void DiscoveryGraph::participantRemoved(const std::string& guid_prefix) {
  participants_.erase(guid_prefix);
  std::erase_if(endpoints_,
                [&](const auto& entry) { return entry.second.participant == guid_prefix; });
}

void DiscoveryGraph::endpointDiscovered(const std::string& guid,
                                        const std::string& participant_guid_prefix,
                                        const std::string& topic, const std::string& type,
                                        bool is_writer) {
  endpoints_[guid] = Endpoint{participant_guid_prefix, topic, type, is_writer};
}

void DiscoveryGraph::endpointRemoved(const std::string& guid) { endpoints_.erase(guid); }

std::vector<TopicSummary> DiscoveryGraph::topics() const {
  std::map<std::string, TopicSummary> by_name;
  std::map<std::string, std::set<std::string>> types;
  for (const auto& [guid, endpoint] : endpoints_) {
    TopicSummary& topic = by_name[endpoint.topic];
    topic.name = endpoint.topic;
    (endpoint.is_writer ? topic.writers : topic.readers) += 1;
    types[endpoint.topic].insert(endpoint.type);
  }
  std::vector<TopicSummary> out;
  for (auto& [name, topic] : by_name) {
    for (const std::string& type : types[name]) {
      topic.type += (topic.type.empty() ? "" : " | ") + type;
    }
    topic.in_table = dds::findTopic(name) != nullptr;
    out.push_back(std::move(topic));
  }
  return out;
}

std::vector<ParticipantSummary> DiscoveryGraph::participants() const {
  std::map<std::string, ParticipantSummary> by_prefix;
  for (const auto& [prefix, name] : participants_) {
    by_prefix[prefix] = ParticipantSummary{name, prefix, {}, {}};
  }
  for (const auto& [guid, endpoint] : endpoints_) {
    auto it = by_prefix.find(endpoint.participant);
    if (it == by_prefix.end()) {
      // An endpoint whose participant announcement has not been processed yet.
      it = by_prefix
               .emplace(endpoint.participant, ParticipantSummary{"?", endpoint.participant, {}, {}})
               .first;
    }
    (endpoint.is_writer ? it->second.writes : it->second.reads).push_back(endpoint.topic);
  }
  std::vector<ParticipantSummary> out;
  for (auto& [prefix, p] : by_prefix) {
    for (auto* list : {&p.writes, &p.reads}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
    out.push_back(std::move(p));
  }
  std::sort(out.begin(), out.end(), [](const ParticipantSummary& a, const ParticipantSummary& b) {
    return std::tie(a.name, a.guid_prefix) < std::tie(b.name, b.guid_prefix);
  });
  return out;
}

std::string formatListing(const DiscoveryGraph& graph, const std::string& heading) {
  const std::vector<TopicSummary> topics = graph.topics();
  const std::vector<ParticipantSummary> participants = graph.participants();
  std::ostringstream out;
  out << heading << ": " << plural(topics.size(), "topic") << ", "
      << plural(participants.size(), "participant") << '\n';
  std::vector<std::string> names;
  std::vector<std::string> types;
  for (const TopicSummary& t : topics) {
    names.push_back(t.name);
    types.push_back(t.type);
  }
  out << "topics:\n";
  for (const TopicSummary& t : topics) {
    out << "  " << padded(t.name, widest(names)) << "  " << padded(t.type, widest(types)) << "  "
        << plural(t.writers, "writer") << ", " << plural(t.readers, "reader")
        << (t.in_table ? "" : "  (not in the topic table)") << '\n';
  }
  std::vector<std::string> participant_names;
  for (const ParticipantSummary& p : participants) {
    participant_names.push_back(p.name);
  }
  out << "participants:\n";
  for (const ParticipantSummary& p : participants) {
    out << "  " << padded(p.name, widest(participant_names)) << "  " << p.guid_prefix;
    if (!p.writes.empty()) {
      out << "  writes " << joined(p.writes);
    }
    if (!p.reads.empty()) {
      out << (p.writes.empty() ? "  reads " : "; reads ") << joined(p.reads);
    }
    out << '\n';
  }
  return out.str();
}

Json listingJson(const DiscoveryGraph& graph, const std::string& heading) {
  Json out = Json::object();
  out["domain"] = heading;
  out["topics"] = Json::array();
  for (const TopicSummary& t : graph.topics()) {
    out["topics"].push_back(Json{{"name", t.name},
                                 {"type", t.type},
                                 {"writers", t.writers},
                                 {"readers", t.readers},
                                 {"in_table", t.in_table}});
  }
  out["participants"] = Json::array();
  for (const ParticipantSummary& p : graph.participants()) {
    out["participants"].push_back(Json{{"name", p.name},
                                       {"guid_prefix", p.guid_prefix},
                                       {"writes", p.writes},
                                       {"reads", p.reads}});
  }
  return out;
}

}  // namespace omni::tools::topic

#pragma once
// What `omni-topic list` learned from discovery: the remote participants and their user
// endpoints, fed from Fast DDS's participant listener (commands.cpp) and turned into the listing.
// Identifiers are the GUIDs as text, so this class knows nothing of DDS.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "message_json.hpp"

namespace omni::tools::topic {

struct TopicSummary {
  std::string name;
  std::string type;  ///< the type name the endpoints announce (several: joined by " | ")
  std::size_t writers = 0;
  std::size_t readers = 0;
  bool in_table = false;  ///< whether the stack's topic table (common/dds/topics.hpp) has it
};

struct ParticipantSummary {
  std::string name;  ///< the participant's name (a service names it after itself)
  std::string guid_prefix;
  std::vector<std::string> writes;  ///< topic names, sorted, each once
  std::vector<std::string> reads;
};

class DiscoveryGraph {
 public:
  void participantDiscovered(const std::string& guid_prefix, const std::string& name);
  /// Also forgets the participant's endpoints.
  void participantRemoved(const std::string& guid_prefix);
  void endpointDiscovered(const std::string& guid, const std::string& participant_guid_prefix,
                          const std::string& topic, const std::string& type, bool is_writer);
  void endpointRemoved(const std::string& guid);

  /// The topics with at least one endpoint, sorted by name.
  std::vector<TopicSummary> topics() const;
  /// The participants, sorted by name, then GUID prefix.
  std::vector<ParticipantSummary> participants() const;

 private:
  struct Endpoint {
    std::string participant;
    std::string topic;
    std::string type;
    bool is_writer = false;
  };
  std::map<std::string, std::string> participants_;  // GUID prefix -> name
  std::map<std::string, Endpoint> endpoints_;        // GUID -> endpoint
};

/// The listing as text: a header line (`heading`), the topics with type and writer/reader
/// counts, then the participants with what they write and read.
std::string formatListing(const DiscoveryGraph& graph, const std::string& heading);
/// The same as one JSON object: {"domain": heading, "topics": [...], "participants": [...]}.
Json listingJson(const DiscoveryGraph& graph, const std::string& heading);

}  // namespace omni::tools::topic

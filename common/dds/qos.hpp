#pragma once
// Comparison of Fast DDS QoS objects with the topic table: the one check that keeps the XML
// profiles and topics.hpp in agreement, used at entity creation and by the tests.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>
#include <vector>

#include "dds/topics.hpp"

namespace omni::dds {

/// The ways in which a writer QoS differs from the table's row (reliability, durability,
/// keep-last history and depth, deadline, lifespan), one readable line each; empty if it agrees.
/// Data sharing must also be off for every topic: Fast DDS 2.9's data-sharing delivery was seen
/// to spin forever in this stack's tests (deploy/dds/omniteam_profiles.xml).
std::vector<std::string> qosMismatches(const TopicSpec& spec,
                                       const eprosima::fastdds::dds::DataWriterQos& qos);
/// The same for a reader QoS.
std::vector<std::string> qosMismatches(const TopicSpec& spec,
                                       const eprosima::fastdds::dds::DataReaderQos& qos);

}  // namespace omni::dds

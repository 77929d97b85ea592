#include "dds/topics.hpp"

#include <array>

namespace omni::dds {
namespace {

using std::chrono::milliseconds;

constexpr TopicQos kSensorStream{Reliability::BestEffort, Durability::Volatile, 1, {}, {}};

// The reasons for each row are in topics.hpp.
constexpr std::array<TopicSpec, kTopicCount> kTable{{
    {TopicId::CameraImage, "camera/image", "omni::msg::CameraImage", kOnRobot, kSensorStream, true},
    {TopicId::VisionFeatures, "vision/features", "omni::msg::VisionFeatures", kOnRobot,
     kSensorStream},
    {TopicId::Odometry, "robot/odometry", "omni::msg::Odometry", kOnRobot, kSensorStream},
    {TopicId::RobotStatus, "robot/status", "omni::msg::RobotStatus", kOnRobot, kSensorStream},
    {TopicId::DriveCommand,
     "robot/drive",
     "omni::msg::DriveCommand",
     kOnRobot,
     {Reliability::Reliable, Durability::Volatile, 1, milliseconds(100), {}}},
    {TopicId::WorldModel, "world/model", "omni::msg::WorldModel", kOnRobot, kSensorStream},
    {TopicId::TeamIntent, "team/intent", "omni::msg::TeamIntent", kOnRobot, kSensorStream},
    {TopicId::TeamMates,
     "team/mates",
     "omni::msg::TeamMateState",
     kOnRobot | kOnTeam,
     {Reliability::BestEffort, Durability::Volatile, 1, {}, milliseconds(1000)}},
    {TopicId::RefereeState,
     "referee/state",
     "omni::msg::RefereeState",
     kOnRobot | kOnTeam,
     {Reliability::Reliable, Durability::TransientLocal, 1, {}, {}}},
    {TopicId::SimTick,
     "sim/tick",
     "omni::msg::SimTick",
     kOnField | kOnRobot,
     {Reliability::Reliable, Durability::TransientLocal, 1, {}, {}}},
    {TopicId::Health,
     "system/health",
     "omni::msg::Health",
     kOnRobot | kOnTeam | kOnField,
     {Reliability::Reliable, Durability::TransientLocal, 1, {}, {}}},
    {TopicId::CameraSimFeatures,
     "camera/sim_features",
     "omni::msg::VisionFeatures",
     kOnRobot,
     {Reliability::Reliable, Durability::Volatile, 1, {}, {}}},
    {TopicId::SimSensing,
     "sim/sensing",
     "omni::msg::SimSensing",
     kOnField,
     {Reliability::Reliable, Durability::Volatile, 1, {}, {}}},
    {TopicId::SimBoards,
     "sim/boards",
     "omni::msg::SimBoard",
     kOnField,
     {Reliability::Reliable, Durability::TransientLocal, 1, {}, {}}},
    {TopicId::SimTruth,
     "sim/truth",
     "omni::msg::SimTruth",
     kOnField,
     {Reliability::Reliable, Durability::Volatile, 100, {}, {}}},
    {TopicId::ArbiterCall,
     "arbiter/call",
     "omni::msg::ArbiterCall",
     kOnField,
     {Reliability::Reliable, Durability::TransientLocal, 32, {}, {}}},
    {TopicId::SimControl,
     "sim/control",
     "omni::msg::SimControl",
     kOnField,
     {Reliability::Reliable, Durability::Volatile, 16, {}, {}}},
    {TopicId::MatchReport,
     "arbiter/report",
     "omni::msg::MatchReport",
     kOnField,
     {Reliability::Reliable, Durability::TransientLocal, 1, {}, {}}},
}};

constexpr bool tableInIdOrder() {
  for (std::size_t i = 0; i < kTable.size(); ++i) {
    if (static_cast<std::size_t>(kTable[i].id) != i) {
      return false;
    }
  }
  return true;
}
static_assert(tableInIdOrder(), "topic table rows must follow the TopicId order");

}  // namespace

std::span<const TopicSpec> topicTable() { return kTable; }

const TopicSpec& topicSpec(TopicId id) { return kTable.at(static_cast<std::size_t>(id)); }

const TopicSpec* findTopic(std::string_view name) {
  for (const TopicSpec& spec : kTable) {
    if (spec.name == name) {
      return &spec;
    }
  }
  return nullptr;
}

bool carriedOn(const TopicSpec& spec, DomainKind kind) {
  switch (kind) {
    case DomainKind::Robot:
      return (spec.domains & kOnRobot) != 0;
    case DomainKind::Team:
      return (spec.domains & kOnTeam) != 0;
    case DomainKind::Field:
      return (spec.domains & kOnField) != 0;
  }
  return false;
}

}  // namespace omni::dds

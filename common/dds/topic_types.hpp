#pragma once
// The compile-time link from each TopicId to its generated type and TopicDataType, for generic
// code that handles every topic (tests, recorders, the topic inspection tool). Including this
// header pulls in every generated message header; code that uses one topic includes only that
// topic's "msg/<file>.h" and "msg/<file>PubSubTypes.h".
//
//   omni::dds::visitTopic(id, [&]<class T, class PubSubT>() {
//     omni::dds::Reader<T, PubSubT> reader(participant, id);
//   });

#include <stdexcept>
#include <utility>

#include "dds/topics.hpp"
#include "msg/camera_imagePubSubTypes.h"
#include "msg/drive_commandPubSubTypes.h"
#include "msg/healthPubSubTypes.h"
#include "msg/matchPubSubTypes.h"
#include "msg/odometryPubSubTypes.h"
#include "msg/refereePubSubTypes.h"
#include "msg/robot_statusPubSubTypes.h"
#include "msg/sim_tickPubSubTypes.h"
#include "msg/simPubSubTypes.h"
#include "msg/team_matePubSubTypes.h"
#include "msg/vision_featuresPubSubTypes.h"
#include "msg/world_modelPubSubTypes.h"

namespace omni::dds {

/// TopicTypes<id>::Type is the generated type of topic `id`, TopicTypes<id>::PubSub its
/// TopicDataType.
template <TopicId id>
struct TopicTypes;

#define OMNI_DDS_TOPIC_TYPES(topic_id, type)      \
  template <>                                     \
  struct TopicTypes<TopicId::topic_id> {          \
    using Type = ::omni::msg::type;               \
    using PubSub = ::omni::msg::type##PubSubType; \
  }

OMNI_DDS_TOPIC_TYPES(CameraImage, CameraImage);
OMNI_DDS_TOPIC_TYPES(VisionFeatures, VisionFeatures);
OMNI_DDS_TOPIC_TYPES(Odometry, Odometry);
OMNI_DDS_TOPIC_TYPES(RobotStatus, RobotStatus);
OMNI_DDS_TOPIC_TYPES(DriveCommand, DriveCommand);
OMNI_DDS_TOPIC_TYPES(WorldModel, WorldModel);
OMNI_DDS_TOPIC_TYPES(TeamIntent, TeamIntent);
OMNI_DDS_TOPIC_TYPES(TeamMates, TeamMateState);
OMNI_DDS_TOPIC_TYPES(RefereeState, RefereeState);
OMNI_DDS_TOPIC_TYPES(SimTick, SimTick);
OMNI_DDS_TOPIC_TYPES(Health, Health);
OMNI_DDS_TOPIC_TYPES(CameraSimFeatures, VisionFeatures);
OMNI_DDS_TOPIC_TYPES(SimSensing, SimSensing);
OMNI_DDS_TOPIC_TYPES(SimBoards, SimBoard);
OMNI_DDS_TOPIC_TYPES(SimTruth, SimTruth);
OMNI_DDS_TOPIC_TYPES(ArbiterCall, ArbiterCall);
OMNI_DDS_TOPIC_TYPES(SimControl, SimControl);
OMNI_DDS_TOPIC_TYPES(MatchReport, MatchReport);

#undef OMNI_DDS_TOPIC_TYPES

/// Calls `f.template operator()<T, PubSubT>()` with the types of topic `id` and returns its
/// result; `f` is typically a lambda with a template parameter list.
template <class F>
decltype(auto) visitTopic(TopicId id, F&& f) {
  switch (id) {
#define OMNI_DDS_VISIT(topic_id)       \
  case TopicId::topic_id:              \
    return std::forward<F>(f).template \
    operator()<TopicTypes<TopicId::topic_id>::Type, TopicTypes<TopicId::topic_id>::PubSub>()
    OMNI_DDS_VISIT(CameraImage);
    OMNI_DDS_VISIT(VisionFeatures);
    OMNI_DDS_VISIT(Odometry);
    OMNI_DDS_VISIT(RobotStatus);
    OMNI_DDS_VISIT(DriveCommand);
    OMNI_DDS_VISIT(WorldModel);
    OMNI_DDS_VISIT(TeamIntent);
    OMNI_DDS_VISIT(TeamMates);
    OMNI_DDS_VISIT(RefereeState);
    OMNI_DDS_VISIT(SimTick);
    OMNI_DDS_VISIT(Health);
    OMNI_DDS_VISIT(CameraSimFeatures);
    OMNI_DDS_VISIT(SimSensing);
    OMNI_DDS_VISIT(SimBoards);
    OMNI_DDS_VISIT(SimTruth);
    OMNI_DDS_VISIT(ArbiterCall);
    OMNI_DDS_VISIT(SimControl);
    OMNI_DDS_VISIT(MatchReport);
#undef OMNI_DDS_VISIT
  }
  throw std::invalid_argument("unknown TopicId");
}

}  // namespace omni::dds

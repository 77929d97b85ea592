#pragma once
// Every IDL type of idl/*.idl as JSON, for `omni-topic echo`. fastddsgen 2.3 generates no
// reflection, so this is the one place that knows the field lists; tests/integration/topic checks
// it against the IDL files (every struct's keys, in IDL order; every enum's names).
//
// The mapping:
// - a struct is an object with the IDL field names as keys, in IDL order; nested structs nest;
// - integers and booleans are JSON numbers and booleans (octet and uint8 are numbers, not
//   characters); strings are strings;
// - a double is a number when finite, else the string "nan", "inf" or "-inf" (JSON has no such
//   numbers, and a NaN is exactly what a debugging user must see);
// - arrays and sequences are JSON arrays; a sequence or array longer than
//   JsonOptions::array_limit elements (camera/image's pixel data) becomes
//   {"length": N, "first": [the first kArrayHeadLength elements]};
// - an enum is its enumerator's name ("STAGE_FIRST_HALF"); a value outside the enum (a corrupt or
//   newer writer) is its number.

#include <cstddef>
#include <nlohmann/json.hpp>

#include "msg/camera_image.h"
#include "msg/drive_command.h"
#include "msg/health.h"
#include "msg/match.h"
#include "msg/odometry.h"
#include "msg/referee.h"
#include "msg/robot_status.h"
#include "msg/sim.h"
#include "msg/sim_tick.h"
#include "msg/team_mate.h"
#include "msg/vision_features.h"
#include "msg/world_model.h"

namespace omni::tools::topic {

using Json = nlohmann::ordered_json;

/// Elements shown of a sequence that is longer than the limit.
inline constexpr std::size_t kArrayHeadLength = 16;

struct JsonOptions {
  /// Sequences and arrays with more elements are summarised; 0: never.
  std::size_t array_limit = 1024;
};

Json toJson(const msg::Vec2& m, const JsonOptions& options = {});
Json toJson(const msg::Pose2D& m, const JsonOptions& options = {});
Json toJson(const msg::Twist2D& m, const JsonOptions& options = {});
Json toJson(const msg::CameraImage& m, const JsonOptions& options = {});
Json toJson(const msg::DriveCommand& m, const JsonOptions& options = {});
Json toJson(const msg::CycleTimeStats& m, const JsonOptions& options = {});
Json toJson(const msg::HealthCounter& m, const JsonOptions& options = {});
Json toJson(const msg::HealthValue& m, const JsonOptions& options = {});
Json toJson(const msg::Health& m, const JsonOptions& options = {});
Json toJson(const msg::Odometry& m, const JsonOptions& options = {});
Json toJson(const msg::RobotPenalty& m, const JsonOptions& options = {});
Json toJson(const msg::RefereeState& m, const JsonOptions& options = {});
Json toJson(const msg::ArbiterCall& m, const JsonOptions& options = {});
Json toJson(const msg::SimControl& m, const JsonOptions& options = {});
Json toJson(const msg::ViolationCount& m, const JsonOptions& options = {});
Json toJson(const msg::MatchReport& m, const JsonOptions& options = {});
Json toJson(const msg::RobotStatus& m, const JsonOptions& options = {});
Json toJson(const msg::SimSensing& m, const JsonOptions& options = {});
Json toJson(const msg::SimBoard& m, const JsonOptions& options = {});
Json toJson(const msg::RobotTruth& m, const JsonOptions& options = {});
Json toJson(const msg::SimEvent& m, const JsonOptions& options = {});
Json toJson(const msg::SimTruth& m, const JsonOptions& options = {});
Json toJson(const msg::SimTick& m, const JsonOptions& options = {});
Json toJson(const msg::TeamIntent& m, const JsonOptions& options = {});
Json toJson(const msg::TeamMateState& m, const JsonOptions& options = {});
Json toJson(const msg::BallCandidate& m, const JsonOptions& options = {});
Json toJson(const msg::ObstacleCandidate& m, const JsonOptions& options = {});
Json toJson(const msg::LinePoint& m, const JsonOptions& options = {});
Json toJson(const msg::VisionFeatures& m, const JsonOptions& options = {});
Json toJson(const msg::PoseWithCovariance& m, const JsonOptions& options = {});
Json toJson(const msg::BallEstimate& m, const JsonOptions& options = {});
Json toJson(const msg::ObstacleEstimate& m, const JsonOptions& options = {});
Json toJson(const msg::WorldModel& m, const JsonOptions& options = {});

Json toJson(msg::RefereeStage value);
Json toJson(msg::RefereeCommand value);
Json toJson(msg::Role value);
Json toJson(msg::Intention value);
Json toJson(msg::SimEventKind value);
Json toJson(msg::SimControlKind value);

}  // namespace omni::tools::topic

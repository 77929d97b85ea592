#include "message_json.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace omni::tools::topic {
namespace {

// Enumerator names in IDL order (tests/integration/topic checks them against the IDL).
constexpr std::array<const char*, 10> kStageNames{
    "STAGE_PRE_GAME",           "STAGE_FIRST_HALF",           "STAGE_HALF_TIME",
    "STAGE_SECOND_HALF",        "STAGE_OVERTIME_BREAK",       "STAGE_OVERTIME_FIRST_HALF",
    "STAGE_OVERTIME_HALF_TIME", "STAGE_OVERTIME_SECOND_HALF", "STAGE_PENALTY_SHOOTOUT",
    "STAGE_POST_GAME"};
constexpr std::array<const char*, 30> kCommandNames{
    "COMMAND_NONE",          "COMMAND_STOP",
    "COMMAND_START",         "COMMAND_DROP_BALL",
    "COMMAND_KICKOFF",       "COMMAND_FREEKICK",
    "COMMAND_GOALKICK",      "COMMAND_THROWIN",
    "COMMAND_CORNER",        "COMMAND_PENALTY",
    "COMMAND_GOAL",          "COMMAND_PARK",
    "COMMAND_RESET",         "COMMAND_END_PART",
    "COMMAND_REPAIR",        "COMMAND_YELLOW_CARD",
    "COMMAND_RED_CARD",      "COMMAND_SUBSTITUTION",
    "COMMAND_SUBGOAL",       "COMMAND_REPAIR_END",
    "COMMAND_DOUBLE_YELLOW", "COMMAND_IS_ALIVE",
    "COMMAND_FIRST_HALF",    "COMMAND_SECOND_HALF",
    "COMMAND_FIRST_HALF_OVERTIME", "COMMAND_SECOND_HALF_OVERTIME",
    "COMMAND_HALF_TIME",     "COMMAND_END_GAME",
    "COMMAND_GAME_OVER",     "COMMAND_WELCOME"};
constexpr std::array<const char*, 2> kSimControlNames{"SIM_CONTROL_PLACE_BALL",
                                                      "SIM_CONTROL_PLACE_ROBOT"};
constexpr std::array<const char*, 5> kRoleNames{"ROLE_NONE", "ROLE_GOALKEEPER", "ROLE_ATTACKER",
                                                "ROLE_SUPPORTER", "ROLE_DEFENDER"};
constexpr std::array<const char*, 7> kIntentionNames{
    "INTENTION_IDLE",  "INTENTION_MOVE",    "INTENTION_DRIBBLE", "INTENTION_PASS",
    "INTENTION_SHOOT", "INTENTION_RECEIVE", "INTENTION_BLOCK"};
constexpr std::array<const char*, 4> kSimEventNames{"SIM_EVENT_GOAL", "SIM_EVENT_BALL_OUT",
                                                    "SIM_EVENT_KICK", "SIM_EVENT_COLLISION"};

template <class E, std::size_t N>
Json enumJson(E value, const std::array<const char*, N>& names) {
  const auto number = static_cast<std::underlying_type_t<E>>(value);
  if (number < N) {
    return names[number];
  }
  return number;
}

// The JSON of one field value: scalars, strings, arrays, sequences, enums and nested structs.
class Encoder {
 public:
  explicit Encoder(const JsonOptions& options) : options_(options) {}

  Json operator()(bool v) const { return v; }
  template <std::integral I>
  Json operator()(I v) const {
    return v;
  }
  Json operator()(double v) const {
    if (std::isfinite(v)) {
      return v;
    }
    if (std::isnan(v)) {
      return "nan";
    }
    return v > 0 ? "inf" : "-inf";
  }
  Json operator()(const std::string& v) const { return v; }
  template <class E>
  requires std::is_enum_v<E> Json operator()(E v) const { return toJson(v); }
  template <class T>
  requires std::is_class_v<T> && requires(const T& t, const JsonOptions& o) { toJson(t, o); }
  Json operator()(const T& v) const { return toJson(v, options_); }
  template <class T, std::size_t N>
  Json operator()(const std::array<T, N>& a) const {
    return elements(a);
  }
  template <class T>
  Json operator()(const std::vector<T>& v) const {
    return elements(v);
  }

 private:
  template <class Range>
  Json elements(const Range& range) const {
    const std::size_t length = range.size();
    const bool summarise = options_.array_limit > 0 && length > options_.array_limit;
    const std::size_t shown = summarise ? kArrayHeadLength : length;
    Json out = Json::array();
    for (std::size_t i = 0; i < shown && i < length; ++i) {
      out.push_back((*this)(range[i]));
    }
    if (!summarise) {
      return out;
    }
    Json summary = Json::object();
    summary["length"] = length;
    summary["first"] = std::move(out);
    return summary;
  }

  const JsonOptions& options_;
};

}  // namespace

// One function per struct; F(name) adds the field `name` under its IDL name.
// clang-format off
#define OMNI_JSON_BEGIN(Type)                                      \
  Json toJson(const msg::Type& m, const JsonOptions& options) {    \
    const Encoder encode(options);                                 \
    Json j = Json::object();
#define F(name) j[#name] = encode(m.name());
#define OMNI_JSON_END \
  return j;           \
  }

OMNI_JSON_BEGIN(Vec2) F(x) F(y) OMNI_JSON_END
OMNI_JSON_BEGIN(Pose2D) F(x) F(y) F(theta) OMNI_JSON_END
OMNI_JSON_BEGIN(Twist2D) F(vx) F(vy) F(omega) OMNI_JSON_END

OMNI_JSON_BEGIN(CameraImage)
  F(robot) F(seq) F(stamp_ns) F(width) F(height) F(step) F(encoding) F(data)
OMNI_JSON_END

OMNI_JSON_BEGIN(DriveCommand)
  F(robot) F(seq) F(stamp_ns) F(vx) F(vy) F(omega) F(kick_strength)
OMNI_JSON_END

OMNI_JSON_BEGIN(CycleTimeStats) F(cycles) F(mean_ns) F(p99_ns) F(max_ns) OMNI_JSON_END
OMNI_JSON_BEGIN(HealthCounter) F(name) F(value) OMNI_JSON_END
OMNI_JSON_BEGIN(HealthValue) F(name) F(value) OMNI_JSON_END
OMNI_JSON_BEGIN(Health)
  F(team) F(robot) F(process) F(stamp_ns) F(cycle_time) F(dropped_messages) F(invalid_messages)
  F(last_error) F(counters) F(values)
OMNI_JSON_END

OMNI_JSON_BEGIN(Odometry)
  F(robot) F(seq) F(stamp_ns) F(interval_ns) F(wheel_speeds) F(increment)
OMNI_JSON_END

OMNI_JSON_BEGIN(RobotPenalty) F(team) F(robot) F(yellow_cards) F(red_card) F(in_repair) OMNI_JSON_END
OMNI_JSON_BEGIN(RefereeState)
  F(stamp_ns) F(stage) F(last_command) F(command_target_team) F(score) F(set_piece_owner)
  F(set_piece) F(command_counter) F(command_robot) F(connected) F(penalties)
OMNI_JSON_END

OMNI_JSON_BEGIN(ArbiterCall) F(seq) F(sim_time_ns) F(command) F(target_team) F(robot) OMNI_JSON_END
OMNI_JSON_BEGIN(SimControl)
  F(seq) F(kind) F(position) F(velocity) F(team) F(robot) F(pose)
OMNI_JSON_END
OMNI_JSON_BEGIN(ViolationCount) F(kind) F(team) F(count) OMNI_JSON_END
OMNI_JSON_BEGIN(MatchReport)
  F(sim_time_ns) F(stage) F(last_command) F(score) F(shots) F(possession) F(violations) F(finished)
OMNI_JSON_END

OMNI_JSON_BEGIN(RobotStatus)
  F(robot) F(stamp_ns) F(battery_voltage) F(kicker_ready) F(board_error_flags)
  F(motor_temperatures) F(board_temperature)
OMNI_JSON_END

OMNI_JSON_BEGIN(SimSensing) F(team) F(robot) F(tick) F(features) OMNI_JSON_END
OMNI_JSON_BEGIN(SimBoard) F(team) F(robot) F(port) F(goalkeeper) F(start_pose) OMNI_JSON_END
OMNI_JSON_BEGIN(RobotTruth)
  F(team) F(robot) F(pose) F(velocity) F(wheel_commanded) F(wheel_actual) F(holds_ball)
OMNI_JSON_END
OMNI_JSON_BEGIN(SimEvent) F(kind) F(time_ns) F(position) F(team) F(robot) F(goal_side) OMNI_JSON_END
OMNI_JSON_BEGIN(SimTruth)
  F(tick) F(sim_time_ns) F(robots) F(ball_position) F(ball_velocity) F(events) F(lockstep_timeouts)
OMNI_JSON_END
OMNI_JSON_BEGIN(SimTick) F(tick) F(sim_time_ns) OMNI_JSON_END

OMNI_JSON_BEGIN(TeamIntent) F(robot) F(stamp_ns) F(role) F(intention) F(target) OMNI_JSON_END
OMNI_JSON_BEGIN(TeamMateState)
  F(team) F(robot) F(stamp_ns) F(pose) F(ball) F(role) F(intention) F(target)
OMNI_JSON_END

OMNI_JSON_BEGIN(BallCandidate) F(position) F(confidence) OMNI_JSON_END
OMNI_JSON_BEGIN(ObstacleCandidate) F(position) F(width) F(confidence) OMNI_JSON_END
OMNI_JSON_BEGIN(LinePoint) F(position) F(confidence) OMNI_JSON_END
OMNI_JSON_BEGIN(VisionFeatures)
  F(robot) F(seq) F(stamp_ns) F(balls) F(obstacles) F(line_points)
OMNI_JSON_END

OMNI_JSON_BEGIN(PoseWithCovariance) F(pose) F(covariance) OMNI_JSON_END
OMNI_JSON_BEGIN(BallEstimate) F(valid) F(position) F(velocity) F(confidence) OMNI_JSON_END
OMNI_JSON_BEGIN(ObstacleEstimate) F(position) F(velocity) F(radius) F(confidence) OMNI_JSON_END
OMNI_JSON_BEGIN(WorldModel) F(team) F(robot) F(stamp_ns) F(pose) F(ball) F(obstacles) OMNI_JSON_END

#undef OMNI_JSON_BEGIN
#undef F
#undef OMNI_JSON_END
    // clang-format on

    Json toJson(msg::RefereeStage value) {
  return enumJson(value, kStageNames);
}
Json toJson(msg::RefereeCommand value) { return enumJson(value, kCommandNames); }
Json toJson(msg::Role value) { return enumJson(value, kRoleNames); }
Json toJson(msg::Intention value) { return enumJson(value, kIntentionNames); }
Json toJson(msg::SimEventKind value) { return enumJson(value, kSimEventNames); }
Json toJson(msg::SimControlKind value) { return enumJson(value, kSimControlNames); }

}  // namespace omni::tools::topic

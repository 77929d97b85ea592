#include "comm_server/team_checks.hpp"

#include <cmath>
#include <cstdint>

#include "msg/basic_types.h"

namespace omni::comm_server {
namespace {

bool finiteIn(double v, double bound) { return std::isfinite(v) && std::abs(v) <= bound; }

std::optional<std::string> checkPosition(const msg::Vec2& p, const char* what) {
  if (!finiteIn(p.x(), kMaxCoordinate) || !finiteIn(p.y(), kMaxCoordinate)) {
    return std::string(what) + " not finite or off the field";
  }
  return std::nullopt;
}

std::optional<std::string> checkPose(const msg::Pose2D& p) {
  if (!finiteIn(p.x(), kMaxCoordinate) || !finiteIn(p.y(), kMaxCoordinate)) {
    return std::string("pose position not finite or off the field");
  }
  if (!finiteIn(p.theta(), kMaxHeading)) return std::string("pose heading not finite or unwrapped");
  return std::nullopt;
}

std::optional<std::string> checkBall(const msg::BallEstimate& b) {
  if (!b.valid()) return std::nullopt;  // the other fields are meaningless
  if (auto e = checkPosition(b.position(), "ball position")) return e;
  if (!std::isfinite(b.velocity().x()) || !std::isfinite(b.velocity().y()) ||
      std::hypot(b.velocity().x(), b.velocity().y()) > kMaxBallSpeed) {
    return std::string("ball velocity not finite or too fast");
  }
  if (!(b.confidence() >= 0.0 && b.confidence() <= 1.0)) {
    return std::string("ball confidence outside 0..1");
  }
  return std::nullopt;
}

std::optional<std::string> checkRoleIntention(msg::Role role, msg::Intention intention) {
  if (static_cast<std::uint32_t>(role) > static_cast<std::uint32_t>(msg::ROLE_DEFENDER)) {
    return "unknown role " + std::to_string(static_cast<std::uint32_t>(role));
  }
  if (static_cast<std::uint32_t>(intention) > static_cast<std::uint32_t>(msg::INTENTION_BLOCK)) {
    return "unknown intention " + std::to_string(static_cast<std::uint32_t>(intention));
  }
  return std::nullopt;
}

bool teamSlotOrNone(std::uint8_t slot) { return slot == 0 || slot == 1 || slot == msg::NO_TEAM; }

}  // namespace

std::optional<std::string> checkWorldModel(const msg::WorldModel& m, int team, int robot) {
  if (m.team() != team || m.robot() != robot) {
    return "world model of team " + std::to_string(m.team()) + " robot " +
           std::to_string(m.robot()) + " on this robot's domain";
  }
  if (m.stamp_ns() < 0) return std::string("negative stamp");
  if (auto e = checkPose(m.pose().pose())) return e;
  return checkBall(m.ball());
}

std::optional<std::string> checkTeamIntent(const msg::TeamIntent& m, int robot) {
  if (m.robot() != robot) return "intent of robot " + std::to_string(m.robot());
  if (m.stamp_ns() < 0) return std::string("negative stamp");
  if (auto e = checkRoleIntention(m.role(), m.intention())) return e;
  return checkPosition(m.target(), "intent target");
}

std::optional<std::string> checkTeamMate(const msg::TeamMateState& m, int team) {
  if (m.team() != team) return "team mate state of team " + std::to_string(m.team());
  if (m.robot() < 1 || m.robot() > msg::MAX_ROBOTS_PER_TEAM) {
    return "team mate state of robot " + std::to_string(m.robot());
  }
  if (m.stamp_ns() < 0) return std::string("negative stamp");
  if (auto e = checkPose(m.pose())) return e;
  if (auto e = checkBall(m.ball())) return e;
  if (auto e = checkRoleIntention(m.role(), m.intention())) return e;
  return checkPosition(m.target(), "target");
}

std::optional<std::string> checkRefereeState(const msg::RefereeState& m) {
  if (m.stamp_ns() < 0) return std::string("negative stamp");
  if (static_cast<std::uint32_t>(m.stage()) > static_cast<std::uint32_t>(msg::STAGE_POST_GAME)) {
    return "unknown stage " + std::to_string(static_cast<std::uint32_t>(m.stage()));
  }
  for (const msg::RefereeCommand c : {m.last_command(), m.set_piece()}) {
    if (static_cast<std::uint32_t>(c) > static_cast<std::uint32_t>(msg::COMMAND_WELCOME)) {  // the enum's last
      return "unknown command " + std::to_string(static_cast<std::uint32_t>(c));
    }
  }
  if (!teamSlotOrNone(m.command_target_team()) || !teamSlotOrNone(m.set_piece_owner())) {
    return std::string("team slot other than 0, 1 or NO_TEAM");
  }
  return std::nullopt;
}

}  // namespace omni::comm_server

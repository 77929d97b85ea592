#include "tactics/play/input_checks.hpp"

#include <cmath>

namespace omni::tactics::play {
namespace {

bool finite(const msg::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
bool finite(const msg::Pose2D& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.theta());
}
bool unitInterval(double c) { return c >= 0.0 && c <= 1.0; }
bool slotOrNone(std::uint8_t t) { return t == 0 || t == 1 || t == msg::NO_TEAM; }

std::optional<std::string> checkBall(const msg::BallEstimate& b) {
  if (b.valid() && !(finite(b.position()) && finite(b.velocity()) && unitInterval(b.confidence()))) {
    return std::string("ball estimate not finite or confidence outside [0, 1]");
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> checkWorld(const msg::WorldModel& w, int team, int robot) {
  if (w.team() != team || w.robot() != robot) {
    return "world model of team " + std::to_string(w.team()) + " robot " +
           std::to_string(w.robot());
  }
  if (!finite(w.pose().pose())) return std::string("pose not finite");
  for (const double c : w.pose().covariance()) {
    if (!std::isfinite(c)) return std::string("pose covariance not finite");
  }
  if (auto bad = checkBall(w.ball())) return bad;
  for (const msg::ObstacleEstimate& o : w.obstacles()) {
    if (!(finite(o.position()) && finite(o.velocity()) && std::isfinite(o.radius()) &&
          o.radius() >= 0.0 && unitInterval(o.confidence()))) {
      return std::string("obstacle estimate invalid");
    }
  }
  return std::nullopt;
}

std::optional<std::string> checkReferee(const msg::RefereeState& s) {
  if (s.stamp_ns() < 0) return std::string("referee state with a negative stamp");
  if (static_cast<int>(s.stage()) < 0 || s.stage() > msg::STAGE_POST_GAME) {
    return "referee stage " + std::to_string(static_cast<int>(s.stage())) + " unknown";
  }
  for (const msg::RefereeCommand c : {s.last_command(), s.set_piece()}) {
    if (static_cast<int>(c) < 0 || c > msg::COMMAND_WELCOME) {
      return "referee command " + std::to_string(static_cast<int>(c)) + " unknown";
    }
  }
  if (!slotOrNone(s.command_target_team()) || !slotOrNone(s.set_piece_owner())) {
    return std::string("referee target team or set-piece owner not a team slot");
  }
  if (s.penalties().size() > 64) return std::string("more than 64 penalties");
  for (const msg::RobotPenalty& p : s.penalties()) {
    if (p.team() > 1 || p.robot() < 1 || p.robot() > 99) {
      return std::string("penalty of an unknown team or robot");
    }
  }
  return std::nullopt;
}

std::optional<std::string> checkMate(const msg::TeamMateState& m, int team, int robot) {
  if (m.team() != team) return "team mate of team " + std::to_string(m.team());
  if (m.robot() < 1 || m.robot() > msg::MAX_ROBOTS_PER_TEAM || m.robot() == robot) {
    return "team mate robot " + std::to_string(m.robot());
  }
  if (m.stamp_ns() < 0) return std::string("team mate with a negative stamp");
  if (!finite(m.pose())) return std::string("team mate pose not finite");
  if (auto bad = checkBall(m.ball())) return "team mate " + *bad;
  if (static_cast<int>(m.role()) < 0 || m.role() > msg::ROLE_DEFENDER ||
      static_cast<int>(m.intention()) < 0 || m.intention() > msg::INTENTION_BLOCK) {
    return std::string("team mate role or intention unknown");
  }
  if (!finite(m.target())) return std::string("team mate target not finite");
  return std::nullopt;
}

}  // namespace omni::tactics::play

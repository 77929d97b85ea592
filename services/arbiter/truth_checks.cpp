#include "arbiter/truth_checks.hpp"

#include <cmath>
#include <set>
#include <utility>

namespace omni::arbiter {
namespace {

constexpr double kMaxPosition = 100.0;  // [m]
constexpr double kMaxSpeed = 100.0;     // [m/s], also [rad/s]
constexpr std::size_t kMaxRobots = 16;
constexpr std::uint8_t kNoTeam = 255;

bool bounded(double v, double limit) { return std::isfinite(v) && std::abs(v) <= limit; }
bool position(const msg::Vec2& v) { return bounded(v.x(), kMaxPosition) && bounded(v.y(), kMaxPosition); }
bool speed(const msg::Vec2& v) { return bounded(v.x(), kMaxSpeed) && bounded(v.y(), kMaxSpeed); }

}  // namespace

std::optional<std::string> truthProblem(const msg::SimTruth& truth) {
  if (truth.sim_time_ns() < 0) return "negative sim_time_ns";
  if (truth.robots().size() > kMaxRobots) return "more than 16 robots";
  std::set<std::pair<int, int>> keys;
  for (const msg::RobotTruth& r : truth.robots()) {
    if (r.team() > 1) return "robot of team " + std::to_string(r.team());
    if (r.robot() < 1 || r.robot() > 8) return "robot number " + std::to_string(r.robot());
    if (!keys.insert({r.team(), r.robot()}).second) return "robot listed twice";
    const msg::Pose2D& p = r.pose();
    if (!bounded(p.x(), kMaxPosition) || !bounded(p.y(), kMaxPosition) || !std::isfinite(p.theta())) {
      return "robot pose not finite or implausible";
    }
    const msg::Twist2D& v = r.velocity();
    if (!bounded(v.vx(), kMaxSpeed) || !bounded(v.vy(), kMaxSpeed) || !bounded(v.omega(), kMaxSpeed)) {
      return "robot velocity not finite or implausible";
    }
  }
  if (!position(truth.ball_position()) || !speed(truth.ball_velocity())) return "ball not finite or implausible";
  for (const msg::SimEvent& e : truth.events()) {
    if (e.kind() != msg::SIM_EVENT_GOAL && e.kind() != msg::SIM_EVENT_BALL_OUT && e.kind() != msg::SIM_EVENT_KICK &&
        e.kind() != msg::SIM_EVENT_COLLISION) {
      return "unknown event kind";
    }
    if (!position(e.position())) return "event position not finite or implausible";
    if (e.team() > 1 && e.team() != kNoTeam) return "event team " + std::to_string(e.team());
    if (e.kind() == msg::SIM_EVENT_GOAL && e.goal_side() != 1 && e.goal_side() != -1) return "goal without a side";
    if ((e.kind() == msg::SIM_EVENT_KICK || e.kind() == msg::SIM_EVENT_COLLISION) && e.team() == kNoTeam) {
      return "kick or collision without a robot";
    }
  }
  return std::nullopt;
}

}  // namespace omni::arbiter

#include "referee_bridge/worldstate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "comm_server/team_checks.hpp"

namespace omni::referee_bridge {
namespace {

using nlohmann::json;

constexpr std::int64_t kMaxVelocityGapNs = 1'000'000'000;

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a;
}

bool engagesBall(msg::Intention i) {
  return i == msg::INTENTION_DRIBBLE || i == msg::INTENTION_PASS || i == msg::INTENTION_SHOOT;
}

}  // namespace

std::string intentionName(msg::Intention intention) {
  switch (intention) {
    case msg::INTENTION_IDLE:
      return "idle";
    case msg::INTENTION_MOVE:
      return "move";
    case msg::INTENTION_DRIBBLE:
      return "dribble";
    case msg::INTENTION_PASS:
      return "pass";
    case msg::INTENTION_SHOOT:
      return "shoot";
    case msg::INTENTION_RECEIVE:
      return "receive";
    case msg::INTENTION_BLOCK:
      return "block";
  }
  return "idle";
}

WorldstateBuilder::WorldstateBuilder(std::string team_name, int team_slot, std::int64_t lifespan_ns)
    : team_name_(std::move(team_name)), team_slot_(team_slot), lifespan_ns_(lifespan_ns) {
  if (team_slot != 0 && team_slot != 1) {
    throw std::invalid_argument("WorldstateBuilder: team slot must be 0 or 1");
  }
  if (lifespan_ns <= 0) throw std::invalid_argument("WorldstateBuilder: lifespan must be > 0");
}

std::optional<std::string> WorldstateBuilder::onTeamMate(const msg::TeamMateState& mate,
                                                         std::int64_t received_ns) {
  if (auto problem = comm_server::checkTeamMate(mate, team_slot_)) return problem;
  Mate next;
  next.state = mate;
  next.received_ns = received_ns;
  const auto it = mates_.find(mate.robot());
  if (it != mates_.end()) {
    const msg::TeamMateState& prev = it->second.state;
    const std::int64_t dt_ns = mate.stamp_ns() - prev.stamp_ns();
    if (dt_ns == 0) {
      next.vx = it->second.vx;
      next.vy = it->second.vy;
      next.omega = it->second.omega;
    } else if (dt_ns > 0 && dt_ns <= kMaxVelocityGapNs) {
      const double dt = static_cast<double>(dt_ns) * 1e-9;
      next.vx = (mate.pose().x() - prev.pose().x()) / dt;
      next.vy = (mate.pose().y() - prev.pose().y()) / dt;
      next.omega = wrapAngle(mate.pose().theta() - prev.pose().theta()) / dt;
    }
  }
  mates_[mate.robot()] = std::move(next);
  return std::nullopt;
}

json WorldstateBuilder::build(std::int64_t now_ns) {
  std::erase_if(
      mates_, [&](const auto& entry) { return now_ns - entry.second.received_ns > lifespan_ns_; });

  json robots = json::array();
  std::optional<std::int64_t> newest;
  const msg::TeamMateState* best_ball = nullptr;
  std::string team_intention;
  for (const auto& [number, mate] : mates_) {
    const msg::TeamMateState& s = mate.state;
    const double theta = s.pose().theta();
    robots.push_back({
        {"id", number},
        {"pose", {s.pose().x(), s.pose().y(), theta}},
        {"targetPose", {s.target().x(), s.target().y(), theta}},
        {"velocity", {mate.vx, mate.vy, mate.omega}},
        {"intention", intentionName(s.intention())},
        {"ballEngaged", engagesBall(s.intention()) ? 1 : 0},
    });
    if (!newest || mate.received_ns > *newest) newest = mate.received_ns;
    if (s.ball().valid() &&
        (!best_ball || s.ball().confidence() > best_ball->ball().confidence())) {
      best_ball = &s;
    }
    if (s.role() == msg::ROLE_ATTACKER || team_intention.empty()) {
      team_intention = intentionName(s.intention());
    }
  }
  json balls = json::array();
  if (best_ball) {
    const msg::BallEstimate& b = best_ball->ball();
    balls.push_back({{"position", {b.position().x(), b.position().y(), 0.0}},
                     {"velocity", {b.velocity().x(), b.velocity().y(), 0.0}},
                     {"confidence", b.confidence()}});
  }
  const std::int64_t age_ms =
      newest ? std::max<std::int64_t>(0, (now_ns - *newest) / 1'000'000) : 0;
  return json{{"type", "worldstate"},
              {"teamName", team_name_},
              {"intention", team_intention.empty() ? std::string("idle") : team_intention},
              {"ageMs", age_ms},
              {"robots", std::move(robots)},
              {"balls", std::move(balls)},
              {"obstacles", json::array()}};
}

std::string WorldstateBuilder::text(std::int64_t now_ns) {
  // A team name that is not UTF-8 (it comes from the config) is sent with U+FFFD, not refused.
  return build(now_ns).dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace omni::referee_bridge

#include "arbiter/violation_watch.hpp"

#include <cmath>

namespace omni::arbiter {
namespace {

constexpr double kPartnerTolerance = 0.15;  // [m]

double distance(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

double ballDistance(const msg::RobotTruth& r, const msg::SimTruth& truth) {
  return distance(r.pose().x(), r.pose().y(), truth.ball_position().x(), truth.ball_position().y());
}

}  // namespace

std::optional<RobotId> collisionPartner(const msg::SimEvent& event, const msg::SimTruth& truth) {
  const msg::RobotTruth* first = nullptr;
  for (const msg::RobotTruth& r : truth.robots()) {
    if (r.team() == event.team() && r.robot() == event.robot()) first = &r;
  }
  if (first == nullptr) return std::nullopt;
  const double mx = 2.0 * event.position().x() - first->pose().x();
  const double my = 2.0 * event.position().y() - first->pose().y();
  std::optional<RobotId> best;
  double best_d = kPartnerTolerance;
  for (const msg::RobotTruth& r : truth.robots()) {
    if (&r == first) continue;
    const double d = distance(r.pose().x(), r.pose().y(), mx, my);
    if (d <= best_d) {
      best_d = d;
      best = RobotId{r.team(), r.robot()};
    }
  }
  return best;
}

void ViolationWatch::collision(const msg::SimEvent& event, const msg::SimTruth& truth, MatchStats& stats) const {
  const std::optional<RobotId> other = collisionPartner(event, truth);
  if (!other || other->first == event.team()) return;
  stats.violation(Violation::kCollision, event.team());
  stats.violation(Violation::kCollision, other->first);
}

void ViolationWatch::outside(const msg::SimTruth& truth, bool counting, MatchStats& stats) {
  const double hx = config_.field.length / 2.0 + config_.outside_margin_m;
  const double hy = config_.field.width / 2.0 + config_.outside_margin_m;
  std::set<RobotId> now;
  for (const msg::RobotTruth& r : truth.robots()) {
    if (std::abs(r.pose().x()) <= hx && std::abs(r.pose().y()) <= hy) continue;
    const RobotId id{r.team(), r.robot()};
    now.insert(id);
    if (counting && !outside_.contains(id)) stats.violation(Violation::kOutsideField, r.team());
  }
  outside_ = std::move(now);
}

void ViolationWatch::holding(const msg::SimTruth& truth, std::int64_t t_ns, bool in_play, MatchStats& stats) {
  if (!in_play) {
    holdings_.clear();
    return;
  }
  std::map<RobotId, Holding> now;
  for (const msg::RobotTruth& r : truth.robots()) {
    if (!r.holds_ball()) continue;
    const RobotId id{r.team(), r.robot()};
    const auto it = holdings_.find(id);
    Holding h = it != holdings_.end() ? it->second : Holding{t_ns, r.pose().x(), r.pose().y(), false};
    const bool too_long = static_cast<double>(t_ns - h.since_ns) > config_.holding_s * 1e9;
    const bool too_far = distance(r.pose().x(), r.pose().y(), h.x, h.y) > config_.holding_distance_m;
    if (!h.counted && (too_long || too_far)) {
      stats.violation(Violation::kBallHolding, r.team());
      h.counted = true;
    }
    now.emplace(id, h);
  }
  holdings_ = std::move(now);
}

void ViolationWatch::setPieceDistance(const msg::SimTruth& truth, int owner, MatchStats& stats) {
  for (const msg::RobotTruth& r : truth.robots()) {
    if (r.team() == owner || ballDistance(r, truth) >= config_.setpiece_distance_m) continue;
    if (set_piece_counted_.insert({r.team(), r.robot()}).second) {
      stats.violation(Violation::kSetPieceDistance, r.team());
    }
  }
}

bool ViolationWatch::opponentsClear(const msg::SimTruth& truth, int owner) const {
  for (const msg::RobotTruth& r : truth.robots()) {
    if (r.team() != owner && ballDistance(r, truth) < config_.setpiece_distance_m) return false;
  }
  return true;
}

}  // namespace omni::arbiter

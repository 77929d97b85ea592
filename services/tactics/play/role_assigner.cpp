#include "tactics/play/role_assigner.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <set>

namespace omni::tactics::play {
namespace {

std::vector<TeamMember> sortedMembers(const std::vector<TeamMember>& members) {
  std::vector<TeamMember> m = members;
  std::sort(m.begin(), m.end(), [](const TeamMember& a, const TeamMember& b) {
    return a.robot < b.robot;
  });
  m.erase(std::unique(m.begin(), m.end(),
                      [](const TeamMember& a, const TeamMember& b) { return a.robot == b.robot; }),
          m.end());
  return m;
}

std::set<int> robotsOf(const std::vector<TeamMember>& members) {
  std::set<int> out;
  for (const TeamMember& m : members) out.insert(m.robot);
  return out;
}

std::set<int> robotsOf(const Assignment& a) {
  std::set<int> out;
  for (const auto& [robot, role] : a) out.insert(robot);
  return out;
}

std::vector<RoleSlot> defaultSlots(const RoleQuery& q, const std::vector<msg::Role>& roles) {
  const Vec2 ball = q.ball.value_or(Vec2::Zero());
  const Vec2 opponent_goal = -q.own_goal;
  std::vector<RoleSlot> slots;
  for (const msg::Role r : roles) {
    Vec2 p = ball;
    if (r == msg::ROLE_SUPPORTER) p = 0.5 * (ball + opponent_goal);
    if (r == msg::ROLE_DEFENDER) p = q.own_goal;
    slots.push_back({r, p});
  }
  return slots;
}

}  // namespace

std::vector<msg::Role> formation(std::size_t n) {
  std::vector<msg::Role> roles;
  for (std::size_t i = 0; i < n; ++i) {
    roles.push_back(i == 0 ? msg::ROLE_ATTACKER : i == 1 ? msg::ROLE_SUPPORTER : msg::ROLE_DEFENDER);
  }
  return roles;
}

RoleAssigner::RoleAssigner(int goalkeeper_id, double margin, std::int64_t hold_ns)
    : goalkeeper_id_(goalkeeper_id), margin_(margin), hold_ns_(hold_ns) {}

std::size_t RoleAssigner::fieldPlayers(const std::vector<TeamMember>& members) const {
  const std::vector<TeamMember> sorted = sortedMembers(members);
  return static_cast<std::size_t>(std::count_if(sorted.begin(), sorted.end(), [&](const TeamMember& m) {
    return m.robot != goalkeeper_id_;
  }));
}

RoleAssigner::Search RoleAssigner::search(const RoleQuery& q) const {
  Search out{{}, 0.0, std::nullopt};
  std::vector<TeamMember> field;
  for (const TeamMember& m : sortedMembers(q.members)) {
    if (m.robot == goalkeeper_id_) {
      out.best[m.robot] = msg::ROLE_GOALKEEPER;
    } else {
      field.push_back(m);
    }
  }
  if (field.empty()) {
    if (robotsOf(current_) == robotsOf(q.members)) out.current_cost = 0.0;
    return out;
  }
  const std::vector<msg::Role> roles = formation(field.size());
  const std::vector<RoleSlot> slots =
      q.slots.size() == roles.size() ? q.slots : defaultSlots(q, roles);
  // distance[i][j]: field player i to slot j.
  std::vector<std::vector<double>> distance(field.size(), std::vector<double>(slots.size()));
  for (std::size_t i = 0; i < field.size(); ++i) {
    for (std::size_t j = 0; j < slots.size(); ++j) {
      distance[i][j] = (field[i].position - slots[j].position).norm();
    }
  }
  const bool same_members = robotsOf(current_) == robotsOf(q.members);
  std::vector<std::size_t> perm(field.size());  // perm[i]: slot of field player i
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> best_perm = perm;
  do {
    double cost = 0.0;
    bool matches_current = same_members;
    for (std::size_t i = 0; i < field.size(); ++i) {
      cost += distance[i][perm[i]];
      if (matches_current) {
        const auto it = current_.find(field[i].robot);
        matches_current = it != current_.end() && it->second == slots[perm[i]].role;
      }
    }
    if (cost < best - 1e-9) {
      best = cost;
      best_perm = perm;
    }
    if (matches_current && (!out.current_cost || cost < *out.current_cost)) out.current_cost = cost;
  } while (std::next_permutation(perm.begin(), perm.end()));
  for (std::size_t i = 0; i < field.size(); ++i) out.best[field[i].robot] = slots[best_perm[i]].role;
  out.best_cost = best;
  return out;
}

Assignment RoleAssigner::best(const RoleQuery& q) const { return search(q).best; }

const Assignment& RoleAssigner::assign(const RoleQuery& q) {
  Search s = search(q);
  if (!s.current_cost) {  // new members, or the current roles no longer fit the formation
    current_ = std::move(s.best);
    better_since_.reset();
    return current_;
  }
  if (s.best == current_ || s.best_cost + margin_ >= *s.current_cost) {
    better_since_.reset();
    return current_;
  }
  if (!better_since_) better_since_ = q.now_ns;
  if (q.now_ns - *better_since_ >= hold_ns_) {
    current_ = std::move(s.best);
    better_since_.reset();
  }
  return current_;
}

msg::Role RoleAssigner::roleOf(int robot) const {
  const auto it = current_.find(robot);
  return it == current_.end() ? msg::ROLE_NONE : it->second;
}

}  // namespace omni::tactics::play

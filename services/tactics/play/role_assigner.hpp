#pragma once
// RoleAssigner: goalkeeper, attacker, supporter and defenders for the whole team, computed by
// every robot from the data the team shares (the own pose and ball estimate, the team mates'
// team/mates states), so that every robot arrives at the same assignment.
//
// - The goalkeeper is fixed (goalkeeper_id; 0: none) while it is available.
// - Field players fill the formation's slots (formation()):
//     1 field player: attacker; 2: attacker, supporter; k ≥ 3: attacker, supporter and
//     k − 2 defenders.
//   Each slot has a place: the attacker's is the ball, the others' where their behaviour
//   (or the set-piece placement) sends them; the caller gives them (RoleQuery::slots), or by
//   default the supporter's is halfway from the ball to the opponent goal and the defenders'
//   the own goal. The cost of an assignment is the sum of every field player's distance to
//   its slot (the attacker's distance to the ball, the defenders' to their places near the
//   own goal, ...), and the best assignment is the cheapest (all permutations: at most 7!
//   for 7 field players). Ties go to the first permutation of the members sorted by robot
//   number, so the result depends only on the inputs, not their order.
// - Hysteresis: the current assignment (its cost with the same roles, the robots of one role
//   matched to that role's slots at best) is kept unless the best one is cheaper by more than
//   `margin` without a break for at least `hold_ns` of stamp time. A changed set of members
//   (a robot left, came, or was penalized) re-assigns at once.

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "msg/team_mate.h"
#include "tactics/play/play_params.hpp"

namespace omni::tactics::play {

struct TeamMember {
  int robot = 0;
  Vec2 position = Vec2::Zero();
};

struct RoleSlot {
  msg::Role role = msg::ROLE_NONE;
  Vec2 position = Vec2::Zero();
};

struct RoleQuery {
  std::vector<TeamMember> members;  ///< every available robot of the team, the own included
  std::optional<Vec2> ball;         ///< the team's ball (the centre spot when unknown)
  Vec2 own_goal = Vec2::Zero();
  std::int64_t now_ns = 0;
  /// The field players' slots in formation order; empty (or of the wrong size): the defaults.
  std::vector<RoleSlot> slots;
};

using Assignment = std::map<int, msg::Role>;

/// The roles of `field_players` field players, in slot order.
std::vector<msg::Role> formation(std::size_t field_players);

class RoleAssigner {
 public:
  RoleAssigner(int goalkeeper_id, double margin, std::int64_t hold_ns);

  /// The assignment for this cycle (see above).
  const Assignment& assign(const RoleQuery& query);
  /// Role of `robot` in the current assignment; ROLE_NONE when it has none.
  msg::Role roleOf(int robot) const;
  const Assignment& current() const { return current_; }

  /// The best assignment for `query`, without hysteresis.
  Assignment best(const RoleQuery& query) const;
  int goalkeeperId() const { return goalkeeper_id_; }
  /// How many of `members` are field players.
  std::size_t fieldPlayers(const std::vector<TeamMember>& members) const;

 private:
  struct Search {
    Assignment best;
    double best_cost;
    std::optional<double> current_cost;  ///< the cheapest matching with the current roles
  };
  Search search(const RoleQuery& query) const;

  int goalkeeper_id_;
  double margin_;
  std::int64_t hold_ns_;
  Assignment current_;
  std::optional<std::int64_t> better_since_;
};

}  // namespace omni::tactics::play

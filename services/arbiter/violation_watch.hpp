#pragma once
// The rule violations the arbiter counts (it counts them; it does not punish them):
// - set_piece_distance: during a set piece, once the grace time passed, each robot of the team
//   that does not take it within setpiece_distance_m of the ball: once per robot and set piece.
// - ball_holding (thesis ch. 7.1, MSL rules: forces on the ball "for no more than four seconds
//   and a maximal distance of movement of one meter"): a robot holding the ball in play longer
//   than holding_s, or whose centre moved farther than holding_distance_m (straight line) from
//   where it caught it: once per holding.
// - outside_field: a robot centre more than outside_margin_m beyond the outer lines: once per
//   excursion (it counts again after it came back within the margin).
// - collision: a robot-robot contact onset (SIM_EVENT_COLLISION) between robots of different
//   teams: one for each team.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "arbiter/arbiter_config.hpp"
#include "arbiter/match_stats.hpp"
#include "msg/sim.h"

namespace omni::arbiter {

using RobotId = std::pair<int, int>;  // (team, robot)

/// The robot at the far end of a collision event: field_sim reports robot-robot contacts at the
/// midpoint of the two centres and names only the first robot, so the other one is the robot
/// nearest to the first one's mirror image through the contact point (within 0.15 m). Wall and
/// obstacle contacts mirror to a point behind the wall or inside the obstacle, where no robot is.
std::optional<RobotId> collisionPartner(const msg::SimEvent& event, const msg::SimTruth& truth);

class ViolationWatch {
 public:
  explicit ViolationWatch(const ArbiterConfig& config) : config_(config) {}

  void collision(const msg::SimEvent& event, const msg::SimTruth& truth, MatchStats& stats) const;
  /// Updates who is outside; counts new excursions only when `counting`.
  void outside(const msg::SimTruth& truth, bool counting, MatchStats& stats);
  /// Tracks holdings while `in_play` (forgets them otherwise) and counts the long ones.
  void holding(const msg::SimTruth& truth, std::int64_t t_ns, bool in_play, MatchStats& stats);
  /// A new set piece: every robot may be counted once again.
  void beginSetPiece() { set_piece_counted_.clear(); }
  /// Counts the opponents of `owner` too close to the ball.
  void setPieceDistance(const msg::SimTruth& truth, int owner, MatchStats& stats);
  /// No robot of the other team than `owner` is within the set piece distance of the ball.
  bool opponentsClear(const msg::SimTruth& truth, int owner) const;

 private:
  struct Holding {
    std::int64_t since_ns;
    double x, y;
    bool counted;
  };

  ArbiterConfig config_;
  std::set<RobotId> outside_;
  std::map<RobotId, Holding> holdings_;
  std::set<RobotId> set_piece_counted_;
};

}  // namespace omni::arbiter

#pragma once
// Validation of what crosses the team network. Each check returns why a message must be
// dropped, or nothing when it is fine: non-finite numbers, positions off any field, enums out
// of range, negative stamps, a wrong team or robot.

#include <optional>
#include <string>

#include "msg/referee.h"
#include "msg/team_mate.h"
#include "msg/world_model.h"

namespace omni::comm_server {

/// Bounds a sane message stays in; far beyond a 22 x 14 m MSL field and any robot's speed.
inline constexpr double kMaxCoordinate = 100.0;  ///< |x|, |y| [m]
inline constexpr double kMaxBallSpeed = 50.0;    ///< [m/s]
inline constexpr double kMaxHeading = 4.0;       ///< |theta| [rad]: a wrapped angle and some slack

/// The own world model (robot domain): this team and robot, finite pose, a valid ball finite.
std::optional<std::string> checkWorldModel(const msg::WorldModel& m, int team, int robot);
/// The own tactics' intent (robot domain).
std::optional<std::string> checkTeamIntent(const msg::TeamIntent& m, int robot);
/// A team mate's state (team domain): this team, robot 1..MAX_ROBOTS_PER_TEAM.
std::optional<std::string> checkTeamMate(const msg::TeamMateState& m, int team);
/// The referee state (team domain).
std::optional<std::string> checkRefereeState(const msg::RefereeState& m);

}  // namespace omni::comm_server

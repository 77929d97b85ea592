#pragma once
// Validation of everything play mode receives. A message that fails is dropped and counted
// by Player (frame::kInvalidMessages) and changes nothing.
//  - world/model: the own team and robot, finite pose and covariance, a valid ball and every
//    obstacle finite with confidence in [0, 1], obstacle radius ≥ 0 (Tactics' rules).
//  - referee/state: stage and command inside their enums, target team and set-piece owner a
//    slot or NO_TEAM, at most 64 penalties with team slot 0/1 and robot 1..99, stamp ≥ 0.
//  - team/mates: the own team, robot 1..8 other than the own, finite pose, a valid ball
//    finite with confidence in [0, 1], role and intention inside their enums, finite target.

#include <optional>
#include <string>

#include "msg/referee.h"
#include "msg/team_mate.h"
#include "msg/world_model.h"

namespace omni::tactics::play {

std::optional<std::string> checkWorld(const msg::WorldModel& world, int team, int robot);
std::optional<std::string> checkReferee(const msg::RefereeState& state);
std::optional<std::string> checkMate(const msg::TeamMateState& mate, int team, int robot);

}  // namespace omni::tactics::play

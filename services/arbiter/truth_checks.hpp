#pragma once
// What a sim/truth sample must satisfy before the arbiter uses it.

#include <optional>
#include <string>

#include "msg/sim.h"

namespace omni::arbiter {

/// Why `truth` is unusable, or nothing: every number finite, positions within 100 m and speeds
/// within 100 m/s of plausibility, robots of team 0|1 numbered 1..8 without duplicates, at most
/// 16 robots, event kinds known, event teams 0|1|NO_TEAM, a goal's side +-1, time >= 0.
std::optional<std::string> truthProblem(const msg::SimTruth& truth);

}  // namespace omni::arbiter

#pragma once
// The NMPC's solve statistics as one JSON object, the form omni-experiment reads
// (tactics.nmpc_stats_file): {"solves", "solve_ms_median", "solve_ms_p99", "solve_ms_max",
// "solve_ms_mean", "fallbacks", "timeouts", "failures", "skipped"} (skipped: models
// answered without a solve, tactics.hpp kNmpcSkipped). Times are wall-clock milliseconds of
// the Ipopt call, median and p99 to 0.01 ms (core's SolveTimeStats histogram).

#include <string>

#include "core/nmpc/nmpc_follower.hpp"

namespace omni::tactics {

/// The statistics of `follower` as one line of JSON.
std::string nmpcStatsJson(const core::NmpcFollower& follower);

/// Writes nmpcStatsJson() to `file` (replacing it); false if the file cannot be written.
bool writeNmpcStats(const core::NmpcFollower& follower, const std::string& file);

}  // namespace omni::tactics

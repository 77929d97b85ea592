#pragma once
// The simulation's tick results as field-domain messages (idl/sim.idl).

#include <vector>

#include "field_sim/ground_truth.hpp"
#include "msg/sim.h"

namespace omni::field_sim {

/// One robot's camera output for the tick (features only; the truth labels stay behind).
msg::SimSensing toSensingMessage(const RobotSensing& sensing, std::int64_t stamp_ns);
/// The whole ground truth of the tick.
msg::SimTruth toTruthMessage(const TickResult& tick, std::int64_t stamp_ns,
                             std::uint64_t lockstep_timeouts);

}  // namespace omni::field_sim

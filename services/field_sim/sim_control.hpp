#pragma once
// sim/control (idl/match.idl) applied to the simulation: the arbiter's ball placements and a
// test setup's robot placements. main.cpp takes every sample that arrived while the tick was
// open and applies them, in arrival order, right before the step: they take effect at the
// start of the next tick. A bad sample (unknown kind, a number not finite, a ball faster than
// 20 m/s, a position outside the border wall, an unknown robot) is dropped and counted; it
// never changes the simulation.

#include <cstdint>
#include <optional>
#include <string>

#include "field_sim/field_simulation.hpp"
#include "msg/match.h"

namespace omni::field_sim {

/// Totals of the sim/control samples applySimControl saw.
struct SimControlCounters {
  std::uint64_t balls = 0;    ///< PLACE_BALL applied
  std::uint64_t robots = 0;   ///< PLACE_ROBOT applied
  std::uint64_t invalid = 0;  ///< dropped
};

/// Applies one sample to `sim` and counts it; returns why it was dropped, or nothing.
std::optional<std::string> applySimControl(FieldSimulation& sim, const msg::SimControl& control,
                                           SimControlCounters& counters);

}  // namespace omni::field_sim

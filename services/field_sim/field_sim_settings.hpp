#pragma once
// field_sim's configuration keys (section field_sim of the YAML config) and their mapping onto
// the simulation's FieldSimConfig and the lockstep timing.

#include <cstdint>

#include "field_sim/field_config.hpp"
#include "frame/config.hpp"

namespace omni::field_sim {

struct FieldSimSettings {
  FieldSimConfig sim;
  double lockstep_timeout_ms = 500.0;    ///< a tick waits at most this long for every robot
  double startup_timeout_ms = 30000.0;   ///< the first tick waits this long for the boards
  std::uint64_t max_ticks = 0;           ///< stop after this many ticks; 0 runs until stopped
};

void declareFieldSimKeys(frame::ConfigSchema& schema);
/// Throws frame::ConfigError-like std::invalid_argument naming the key for inconsistent values.
FieldSimSettings readFieldSimSettings(const frame::Config& config);

}  // namespace omni::field_sim

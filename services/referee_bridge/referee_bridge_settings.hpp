#pragma once
// The referee bridge's configuration keys (section referee_bridge of deploy/config/robot.yaml):
//
//   referee_bridge.refbox                HOST:PORT, default 127.0.0.1:28097 (--refbox overrides)
//   referee_bridge.protocol              json | legacy, default json
//   referee_bridge.team_id               the team's RefBox id until WELCOME names it; default
//                                        by slot: 224.16.32.127 (slot 0), 224.16.32.127:1 (slot 1)
//                                        — the ids a local RefBox gives two LOCALHOST clients
//   referee_bridge.legacy_cyan_slot      0 | 1, default 0: the slot the legacy upper case is for
//   referee_bridge.worldstate_hz         1..20, default 10: worldstate messages per second
//   referee_bridge.reconnect_initial_ms  10..10000, default 200: first reconnect delay
//   referee_bridge.reconnect_max_ms      100..60000, default 5000: the delay's cap

#include <cstdint>
#include <string>

#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "referee_bridge/refbox_client.hpp"
#include "referee_bridge/referee_bridge.hpp"

namespace omni::referee_bridge {

/// LOCALHOST's id in refbox/msl_teams.json.
inline constexpr const char* kLocalhostTeamId = "224.16.32.127";
inline constexpr const char* kDefaultRefbox = "127.0.0.1:28097";

struct RefereeBridgeConfig {
  Endpoint refbox;
  BridgeSettings bridge;
  double worldstate_hz = 10.0;
  std::int64_t reconnect_initial_ns = 200'000'000;
  std::int64_t reconnect_max_ns = 5'000'000'000;
};

void declareRefereeBridgeKeys(frame::ConfigSchema& schema);

/// The configuration from the validated keys, the process's identity and the --refbox flag
/// (empty: not given). Throws frame::ConfigError for an endpoint that is not HOST:PORT or a
/// reconnect cap below the initial delay.
RefereeBridgeConfig readRefereeBridgeConfig(const frame::Config& config,
                                            const frame::FrameSettings& frame,
                                            const std::string& refbox_flag);

}  // namespace omni::referee_bridge

#pragma once
// The comm server's configuration keys (section comm_server of deploy/config/robot.yaml):
//
//   comm_server.rate_hz            0.1..10, 10     own team/mates samples per second of message time
//   comm_server.intent_timeout_ms  20..10000, 1000 an older team/intent is sent as ROLE_NONE/IDLE

#include "comm_server/comm_server.hpp"
#include "frame/config.hpp"
#include "frame/frame_keys.hpp"

namespace omni::comm_server {

void declareCommServerKeys(frame::ConfigSchema& schema);

/// The logic's configuration from the validated keys and the process's identity.
CommServerConfig readCommServerConfig(const frame::Config& config, const frame::FrameSettings& frame);

}  // namespace omni::comm_server

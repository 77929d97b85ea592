#include "comm_server/comm_server_settings.hpp"

namespace omni::comm_server {

void declareCommServerKeys(frame::ConfigSchema& s) {
  s.number("comm_server.rate_hz", "own team/mates samples per second of message time (max 10)")
      .range(0.1, 10)
      .defaults(10.0);
  s.integer("comm_server.intent_timeout_ms",
            "a team/intent older than this [ms] is sent as ROLE_NONE / INTENTION_IDLE")
      .range(20, 10000)
      .defaults(1000);
}

CommServerConfig readCommServerConfig(const frame::Config& config, const frame::FrameSettings& frame) {
  CommServerConfig c;
  c.team = frame.team_slot;
  c.robot = frame.robot;
  c.rate_hz = config.get<double>("comm_server.rate_hz");
  c.intent_timeout_ns = config.get<std::int64_t>("comm_server.intent_timeout_ms") * 1'000'000;
  return c;
}

}  // namespace omni::comm_server

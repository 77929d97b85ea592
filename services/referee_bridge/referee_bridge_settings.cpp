#include "referee_bridge/referee_bridge_settings.hpp"

namespace omni::referee_bridge {

void declareRefereeBridgeKeys(frame::ConfigSchema& s) {
  s.text("referee_bridge.refbox", "the referee box as HOST:PORT (--refbox overrides it)")
      .defaults(kDefaultRefbox);
  s.choice("referee_bridge.protocol", {"json", "legacy"},
           "json: RefBox 2.x NUL-framed JSON; legacy: one byte per command (RefBox 1.x)")
      .defaults("json");
  s.text("referee_bridge.team_id",
         "the team's RefBox id until WELCOME names it (default 224.16.32.127, :1 for slot 1)")
      .optional();
  s.integer("referee_bridge.legacy_cyan_slot",
            "legacy protocol: the team slot upper-case (cyan) commands are for")
      .range(0, 1)
      .defaults(0);
  s.number("referee_bridge.worldstate_hz", "worldstate messages to the referee box per second")
      .range(1, 20)
      .defaults(10.0);
  s.integer("referee_bridge.reconnect_initial_ms", "first reconnect delay [ms], doubling")
      .range(10, 10000)
      .defaults(200);
  s.integer("referee_bridge.reconnect_max_ms", "the reconnect delay's cap [ms]")
      .range(100, 60000)
      .defaults(5000);
}

RefereeBridgeConfig readRefereeBridgeConfig(const frame::Config& config,
                                            const frame::FrameSettings& frame,
                                            const std::string& refbox_flag) {
  RefereeBridgeConfig c;
  const std::string source =
      refbox_flag.empty() ? config.origin("referee_bridge.refbox") : std::string("--refbox");
  const std::string text =
      refbox_flag.empty() ? config.get<std::string>("referee_bridge.refbox") : refbox_flag;
  const auto endpoint = parseEndpoint(text);
  if (!endpoint) {
    throw frame::ConfigError(source, std::nullopt, "referee_bridge.refbox",
                             "expected HOST:PORT (port 1..65535), got '" + text + "'");
  }
  c.refbox = *endpoint;

  c.bridge.protocol = config.get<std::string>("referee_bridge.protocol") == "legacy"
                          ? Protocol::Legacy
                          : Protocol::Json;
  c.bridge.team_slot = frame.team_slot;
  c.bridge.team_id = config.find<std::string>("referee_bridge.team_id")
                         .value_or(frame.team_slot == 1 ? std::string(kLocalhostTeamId) + ":1"
                                                        : std::string(kLocalhostTeamId));
  c.bridge.legacy_cyan_slot = config.get<int>("referee_bridge.legacy_cyan_slot");
  c.worldstate_hz = config.get<double>("referee_bridge.worldstate_hz");
  c.reconnect_initial_ns =
      config.get<std::int64_t>("referee_bridge.reconnect_initial_ms") * 1'000'000;
  c.reconnect_max_ns = config.get<std::int64_t>("referee_bridge.reconnect_max_ms") * 1'000'000;
  if (c.reconnect_max_ns < c.reconnect_initial_ns) {
    throw frame::ConfigError(config.origin("referee_bridge.reconnect_max_ms"), std::nullopt,
                             "referee_bridge.reconnect_max_ms",
                             "must not be below referee_bridge.reconnect_initial_ms");
  }
  return c;
}

}  // namespace omni::referee_bridge

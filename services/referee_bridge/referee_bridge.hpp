#pragma once
// RefereeBridge: the bridge's logic between the RefBox's bytes and the published referee state.
// Bytes in (one read of the TCP stream), referee/state samples out, one after every change; no
// sockets and no DDS in here (main.cpp wires it). JSON frames go through the FrameAssembler and
// the command parser, legacy bytes through the LegacyDecoder; both feed the GameStateKeeper.
//
// Bad input is dropped and counted, never applied: every problem counts
// frame::kInvalidMessages and one of the named counters below; its text is returned for a
// rate-limited log line.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "frame/health_stats.hpp"
#include "msg/referee.h"
#include "referee_bridge/command_parser.hpp"
#include "referee_bridge/frame_assembler.hpp"
#include "referee_bridge/game_state.hpp"
#include "referee_bridge/legacy_decoder.hpp"

namespace omni::referee_bridge {

/// Health counter names (system/health), besides frame::kInvalidMessages.
inline constexpr std::string_view kJunkCounter = "refbox_junk";
inline constexpr std::string_view kMalformedCounter = "refbox_malformed";
inline constexpr std::string_view kUnknownCounter = "refbox_unknown";
inline constexpr std::string_view kOversizeCounter = "refbox_oversize";
inline constexpr std::string_view kIgnoredCounter = "refbox_ignored";    ///< empty commands
inline constexpr std::string_view kCommandsCounter = "refbox_commands";  ///< accepted
inline constexpr std::string_view kReconnectsCounter = "refbox_reconnects";
inline constexpr std::string_view kPenaltiesDroppedCounter = "refbox_penalties_dropped";

enum class Protocol : std::uint8_t { Json, Legacy };

struct BridgeSettings {
  Protocol protocol = Protocol::Json;
  int team_slot = 0;         ///< the own slot, 0 or 1
  std::string team_id;       ///< the own RefBox id until a WELCOME names it
  int legacy_cyan_slot = 0;  ///< legacy protocol: the slot upper-case commands are for
};

struct BridgeOutput {
  std::vector<msg::RefereeState> states;  ///< to publish, in order (one per change)
  std::string reply;                      ///< bytes to send back to the box (legacy '*' echo)
  std::vector<std::string> problems;      ///< what was dropped, for the log
  std::vector<std::string> notes;         ///< information for the log (WELCOME, ...)
};

class RefereeBridge {
 public:
  /// Throws std::invalid_argument for a slot other than 0 or 1.
  RefereeBridge(const BridgeSettings& settings, frame::HealthStats& health);

  /// The bytes of one read, arrived at `now_ns`.
  BridgeOutput onBytes(std::string_view bytes, std::int64_t now_ns);
  /// A (re)connection: the safe STOP (connected) until the box sends a command.
  BridgeOutput onConnected(std::int64_t now_ns);
  /// The connection is gone: STOP, not connected.
  BridgeOutput onDisconnected(std::int64_t now_ns);

  /// The state as published now.
  msg::RefereeState current() const;
  const GameStateKeeper& keeper() const noexcept { return keeper_; }
  Protocol protocol() const noexcept { return protocol_; }

 private:
  void onFrame(const std::string& frame, std::int64_t now_ns, BridgeOutput& out);
  void onMessage(const RefboxMessage& message, std::int64_t now_ns, BridgeOutput& out);
  void reject(std::string_view counter, std::string problem, BridgeOutput& out);

  Protocol protocol_;
  frame::HealthStats& health_;
  FrameAssembler assembler_;
  LegacyDecoder legacy_;
  GameStateKeeper keeper_;
  std::uint64_t connections_ = 0;
};

}  // namespace omni::referee_bridge

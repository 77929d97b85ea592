#pragma once
// RefBox: the referee box's behaviour towards the teams' base stations, without sockets (the TCP
// server, tcp_server.hpp, feeds it events and carries out the writes and closes it returns).
//
// - Identity: a connection's source address names its team through the team table; the box
//   has two sides (A, B), like the real box's left and right team. A connection takes the first
//   free side; its team id is the team's multicast address, or that address + ":1" when the
//   other side is held by a connection with the plain id (the same team on both sides, e.g. two
//   base stations on 127.0.0.1). A connection from an unknown subnet, or while both sides are
//   held, is rejected as the real box does: RESET is written to every socket and the new one
//   is closed.
// - WELCOME {targetTeam: id} is written privately to a connection `welcome_delay` after it was
//   accepted (the operator's accept click); never when the delay is unset. Broadcasts reach a
//   connection before its WELCOME, as with the real box.
// - Every other command is broadcast to every open connection, pretty-printed (message_format).
//   Cards and REPAIR are held back until the next game-state change (card_hold_back) and then
//   go in one write with it; several robots of SUBSTITUTION / IS_ALIVE go in one write (a
//   burst). RESET is broadcast, then every connection is closed and the sides are forgotten.
// - What a team writes is checked as worldstate (worldstate_validator), valid and invalid
//   counted per team id.
//
// Time is milliseconds on the caller's monotonic clock (the box's only time is the accept delay).

#include <chrono>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "card_hold_back.hpp"
#include "command_request.hpp"
#include "team_table.hpp"
#include "worldstate_validator.hpp"

namespace omni::refbox {

using ConnectionId = std::uint64_t;
using Millis = std::chrono::milliseconds;

/// The id the real box gives a side without a team (Team.pde resetname).
inline constexpr std::string_view kUnconnectedTeamId = "224.16.32.0";

/// One write to one connection.
struct Write {
  ConnectionId to = 0;
  std::string bytes;
};

/// Something worth a log line.
struct Note {
  enum class Level {
    Info,
    Warn,
    BadInput,  ///< a team sent something invalid (logged rate-limited)
    Rejected,  ///< a connection was rejected (logged rate-limited)
  };
  Level level = Level::Info;
  std::string text;
};

/// What the box wants done: writes (in order), then closes, and log lines.
struct Actions {
  std::vector<Write> writes;
  std::vector<ConnectionId> close;  ///< closed once their writes are out
  std::vector<Note> notes;
  /// How many worldstate messages were checked, and how many of them were invalid.
  int worldstates_valid = 0;
  int worldstates_invalid = 0;

  void append(Actions&& other);
};

struct RefBoxOptions {
  /// Delay from accept to WELCOME; nothing: WELCOME is never sent.
  std::optional<Millis> welcome_delay = Millis(500);
};

class RefBox {
 public:
  RefBox(TeamTable table, RefBoxOptions options);

  /// A connection was accepted from `address` (the peer's IP address as text).
  Actions onConnect(ConnectionId id, const std::string& address, Millis now);
  /// A connection sent `bytes` (worldstate messages, NUL-framed).
  Actions onData(ConnectionId id, std::string_view bytes);
  /// A connection is gone (peer closed, error, or a close the box asked for). Unknown ids are
  /// ignored.
  Actions onClosed(ConnectionId id);
  /// The WELCOMEs due at `now`.
  Actions poll(Millis now);
  /// When poll() has something to do next, if ever.
  std::optional<Millis> nextDeadline() const;

  struct SendResult {
    Actions actions;
    std::string error;  ///< not empty: the request was refused and nothing was sent or held
    bool held = false;  ///< the request's messages were held back (nothing sent now)
  };
  /// Sends (or holds back) one command. Refused: an unknown command or WELCOME, a team command
  /// without a target, a robot id outside 1..99, a robot on a command that carries none,
  /// SUBSTITUTION / IS_ALIVE without one. A target on a command for both teams is dropped. A
  /// side whose connection is gone is addressed by the id it had last; a side that never had a
  /// team (or none since RESET) by kUnconnectedTeamId, as the real box does.
  SendResult send(const CommandRequest& request);
  /// Broadcasts `text` + NUL as it is (for testing a client's parser).
  Actions sendRaw(std::string_view text);

  /// Open connections that got their WELCOME.
  int welcomedTeams() const;
  /// Open connections.
  int openConnections() const { return static_cast<int>(connections_.size()); }
  /// The team id of the connection on `side` (0 = A, 1 = B), if one is there.
  std::optional<std::string> sideId(int side) const;
  const CardHoldBack& holdBack() const { return hold_back_; }

  /// The counters: per team id its connections, worldstate valid / invalid / commands sent;
  /// rejected connections; command messages broadcast.
  nlohmann::json stats() const;
  /// A few lines for a person: the sides, their ids, counters, what is held back.
  std::string statusText() const;

 private:
  struct Connection {
    std::string address;
    int side = -1;
    std::string team_id;
    std::string team_name;
    Millis welcome_due{0};
    bool welcomed = false;
    WorldstateStream stream;
  };
  struct Side {
    std::optional<ConnectionId> connection;
    std::string last_id;
  };
  struct TeamStats {
    std::string name;
    int connections = 0;
    std::uint64_t worldstate_valid = 0;
    std::uint64_t worldstate_invalid = 0;
    std::uint64_t commands_sent = 0;
  };

  Actions broadcast(const std::vector<std::string>& messages, std::string bytes);
  void forget(ConnectionId id);

  TeamTable table_;
  RefBoxOptions options_;
  std::map<ConnectionId, Connection> connections_;
  Side sides_[2];
  CardHoldBack hold_back_;
  std::map<std::string, TeamStats> team_stats_;
  std::uint64_t rejected_ = 0;
  std::uint64_t broadcast_messages_ = 0;
  std::uint64_t raw_messages_ = 0;
};

}  // namespace omni::refbox

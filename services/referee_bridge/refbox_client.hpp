#pragma once
// The TCP client side of the RefBox connection: one non-blocking socket, driven by poll() from
// the bridge's main loop. It connects, reads whatever arrives, writes what is queued, and after a
// failed connect, a close by the box (also the close after RESET) or a socket error it
// reconnects after the Backoff delay. Time is the steady clock: the RefBox is a real-time peer
// (this and the worldstate rate are the bridge's only wall-clock timers).
// Host names are resolved (getaddrinfo, blocking) at every attempt; numeric addresses need no
// resolver.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "referee_bridge/backoff.hpp"

namespace omni::referee_bridge {

struct Endpoint {
  std::string host;
  std::uint16_t port = 0;

  /// "host:port" ("[v6]:port" for an IPv6 address).
  std::string text() const;
};

/// "HOST:PORT" or "[IPV6]:PORT" with PORT 1..65535 and a non-empty host; nullopt otherwise.
std::optional<Endpoint> parseEndpoint(std::string_view text);

struct ClientEvent {
  enum class Kind : std::uint8_t {
    Connected,      ///< a connection is up (the box may greet at once)
    Data,           ///< bytes arrived (all that could be read in this poll)
    Closed,         ///< the connection is gone: closed by the box, or an error (reason)
    ConnectFailed,  ///< an attempt failed (reason); the next one follows the backoff
  };
  Kind kind = Kind::Data;
  std::string data;    ///< Data
  std::string reason;  ///< Closed, ConnectFailed
};

class RefboxClient {
 public:
  /// Bytes queued for sending beyond which send() refuses (the box does not read).
  static constexpr std::size_t kMaxQueuedBytes = 1 << 20;

  /// The first attempt is made at the first poll().
  RefboxClient(Endpoint endpoint, Backoff backoff);
  ~RefboxClient();
  RefboxClient(const RefboxClient&) = delete;
  RefboxClient& operator=(const RefboxClient&) = delete;

  /// Waits at most `max_wait` for the socket (or `wake_fd`, if >= 0, becoming readable), then
  /// does what is due: an attempt whose delay passed, a pending connect, reads, queued writes.
  /// Returns what happened, in order.
  std::vector<ClientEvent> poll(std::chrono::milliseconds max_wait, int wake_fd = -1);

  /// Queues bytes for the box; false (nothing queued) while not connected or when the queue is
  /// full.
  bool send(std::string_view bytes);

  bool connected() const noexcept { return state_ == State::Connected; }
  /// Connections made, the first one included.
  std::uint64_t connections() const noexcept { return connections_; }
  /// The local port of the connection (0 while not connected), e.g. for tests.
  std::uint16_t localPort() const;
  const Endpoint& endpoint() const noexcept { return endpoint_; }

 private:
  enum class State : std::uint8_t { Waiting, Connecting, Connected };
  using Clock = std::chrono::steady_clock;

  std::int64_t nowNs() const;
  void attempt(std::vector<ClientEvent>& events);
  void finishConnect(std::vector<ClientEvent>& events);
  void readAll(std::vector<ClientEvent>& events);
  void flush(std::vector<ClientEvent>& events);
  void becameConnected(std::vector<ClientEvent>& events);
  void fail(std::vector<ClientEvent>& events, std::string reason);
  void lose(std::vector<ClientEvent>& events, std::string reason);
  void closeSocket();

  Endpoint endpoint_;
  Backoff backoff_;
  State state_ = State::Waiting;
  int fd_ = -1;
  std::int64_t next_attempt_ns_ = 0;
  std::string out_;
  std::uint64_t connections_ = 0;
};

}  // namespace omni::referee_bridge

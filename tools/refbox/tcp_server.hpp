#pragma once
// A poll-based TCP server for many clients: non-blocking sockets, one output queue per client,
// closes that first deliver what is queued. It knows nothing of the RefBox; a Handler gets the
// accepts, the bytes and the closes.
//
// A close the owner asks for writes out what is queued, then shuts the socket down for writing
// (the peer reads everything, then end of file) and drains the peer's bytes for up to a second
// before closing, so that no unread data turns the close into a reset that could destroy the
// last message (RESET) in the peer's receive buffer.

#include <chrono>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace omni::refbox {

class TcpServer {
 public:
  using ConnectionId = std::uint64_t;

  /// Gets the server's events (on the thread that calls pollOnce).
  class Handler {
   public:
    virtual ~Handler() = default;
    virtual void onAccept(ConnectionId id, const std::string& address) = 0;
    virtual void onData(ConnectionId id, std::string_view bytes) = 0;
    /// The peer closed, an error ended the connection, or a close asked for is complete.
    virtual void onClosed(ConnectionId id) = 0;
  };

  /// Listens on `bind_address` (IPv4, e.g. "0.0.0.0" or "127.0.0.1") and `port` (0: any free
  /// port, see port()). Throws std::invalid_argument for a bad address, std::system_error when
  /// the socket cannot be bound.
  TcpServer(const std::string& bind_address, int port);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  /// The port listened on.
  int port() const { return port_; }

  /// Queues bytes for a connection (and writes what the socket takes at once). Unknown or
  /// closing connections are ignored. A client that lets more than 8 MiB pile up is dropped.
  void send(ConnectionId id, std::string_view bytes);
  /// Closes a connection once its queued bytes are written.
  void closeAfterFlush(ConnectionId id);

  /// Waits up to `timeout` for socket events and for `extra_fds` to become readable, handles
  /// the sockets (accepts, reads, writes, closes) through `handler`, and returns the extra fds
  /// that are readable.
  std::vector<int> pollOnce(Handler& handler, std::chrono::milliseconds timeout,
                            std::span<const int> extra_fds = {});

  /// Whether nothing is queued or being closed.
  bool idle() const;
  /// Open connections (closing ones included).
  std::size_t connections() const { return connections_.size(); }

 private:
  enum class State { Open, Closing, Draining };
  struct Connection {
    int fd = -1;
    State state = State::Open;
    std::string out;
    std::chrono::steady_clock::time_point drain_until{};
    bool dead = false;  // an error or the peer's end: close at once
  };

  void flush(Connection& connection);
  void acceptAll(Handler& handler);
  void finish(Handler& handler);

  int listen_fd_ = -1;
  // Out of file descriptors: the listen socket stays readable, so it is left out of the poll set
  // until this time instead of spinning.
  std::chrono::steady_clock::time_point accept_pause_until_{};
  int port_ = 0;
  ConnectionId next_id_ = 1;
  std::map<ConnectionId, Connection> connections_;
};

}  // namespace omni::refbox

#include "tcp_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace omni::refbox {
namespace {

constexpr std::size_t kMaxQueuedBytes = 8U * 1024U * 1024U;
constexpr auto kDrainTime = std::chrono::seconds(1);
constexpr auto kAcceptPause = std::chrono::milliseconds(100);

std::system_error systemError(const std::string& what) {
  return std::system_error(errno, std::generic_category(), what);
}

std::string peerAddress(const sockaddr_storage& address) {
  std::array<char, INET6_ADDRSTRLEN> text{};
  if (address.ss_family == AF_INET) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(&address);
    ::inet_ntop(AF_INET, &in->sin_addr, text.data(), text.size());
  } else if (address.ss_family == AF_INET6) {
    const auto* in6 = reinterpret_cast<const sockaddr_in6*>(&address);
    ::inet_ntop(AF_INET6, &in6->sin6_addr, text.data(), text.size());
  }
  return text.data();
}

}  // namespace

TcpServer::TcpServer(const std::string& bind_address, int port) {
  if (port < 0 || port > 65535) {
    throw std::invalid_argument("port " + std::to_string(port) + " is outside 0..65535");
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, bind_address.c_str(), &address.sin_addr) != 1) {
    throw std::invalid_argument("\"" + bind_address + "\" is not an IPv4 address");
  }
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) {
    throw systemError("socket");
  }
  const int one = 1;
  // A restarted box binds its port again at once, while old connections sit in TIME_WAIT.
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const std::system_error error =
        systemError("bind " + bind_address + ":" + std::to_string(port));
    ::close(listen_fd_);
    throw error;
  }
  if (::listen(listen_fd_, 16) != 0) {
    const std::system_error error = systemError("listen");
    ::close(listen_fd_);
    throw error;
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
}

TcpServer::~TcpServer() {
  for (auto& [id, connection] : connections_) {
    (void)id;
    ::close(connection.fd);
  }
  ::close(listen_fd_);
}

void TcpServer::send(ConnectionId id, std::string_view bytes) {
  const auto it = connections_.find(id);
  if (it == connections_.end() || it->second.state != State::Open || it->second.dead) {
    return;
  }
  Connection& connection = it->second;
  connection.out.append(bytes);
  flush(connection);
  if (connection.out.size() > kMaxQueuedBytes) {
    connection.dead = true;
  }
}

void TcpServer::closeAfterFlush(ConnectionId id) {
  const auto it = connections_.find(id);
  if (it != connections_.end() && it->second.state == State::Open) {
    it->second.state = State::Closing;
  }
}

void TcpServer::flush(Connection& connection) {
  while (!connection.out.empty() && !connection.dead) {
    const ssize_t n =
        ::send(connection.fd, connection.out.data(), connection.out.size(), MSG_NOSIGNAL);
    if (n > 0) {
      connection.out.erase(0, static_cast<std::size_t>(n));
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return;
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      connection.dead = true;
    }
  }
}

void TcpServer::acceptAll(Handler& handler) {
  while (true) {
    sockaddr_storage address{};
    socklen_t length = sizeof(address);
    const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length,
                             SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
        accept_pause_until_ = std::chrono::steady_clock::now() + kAcceptPause;
      }
      return;  // EAGAIN, or an aborted connection: nothing more to accept now
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    const ConnectionId id = next_id_++;
    connections_[id].fd = fd;
    handler.onAccept(id, peerAddress(address));
  }
}

std::vector<int> TcpServer::pollOnce(Handler& handler, std::chrono::milliseconds timeout,
                                     std::span<const int> extra_fds) {
  const auto now = std::chrono::steady_clock::now();
  std::vector<pollfd> fds;
  std::vector<ConnectionId> ids;
  const bool accepting = now >= accept_pause_until_;
  fds.push_back({accepting ? listen_fd_ : -1, POLLIN, 0});
  if (!accepting) {
    timeout =
        std::min(timeout, std::chrono::ceil<std::chrono::milliseconds>(accept_pause_until_ - now));
  }
  for (auto& [id, connection] : connections_) {
    short events = POLLIN;
    if (!connection.out.empty()) {
      events |= POLLOUT;
    }
    if (connection.dead || (connection.state == State::Closing && connection.out.empty())) {
      timeout = std::chrono::milliseconds(0);
    }
    if (connection.state == State::Draining) {
      const auto left = std::chrono::ceil<std::chrono::milliseconds>(connection.drain_until - now);
      timeout = std::min(timeout, std::max(left, std::chrono::milliseconds(0)));
    }
    fds.push_back({connection.fd, events, 0});
    ids.push_back(id);
  }
  for (const int fd : extra_fds) {
    fds.push_back({fd, POLLIN, 0});
  }
  const int ms = static_cast<int>(std::max<std::int64_t>(0, timeout.count()));
  const int ready = ::poll(fds.data(), fds.size(), ms);
  std::vector<int> readable;
  if (ready > 0) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto it = connections_.find(ids[i]);
      if (it == connections_.end()) {
        continue;
      }
      Connection& connection = it->second;
      const short revents = fds[i + 1].revents;
      if ((revents & POLLOUT) != 0) {
        flush(connection);
      }
      if ((revents & (POLLIN | POLLHUP | POLLERR)) != 0 && !connection.dead) {
        std::array<char, 65536> buffer;
        const ssize_t n = ::recv(connection.fd, buffer.data(), buffer.size(), 0);
        if (n > 0) {
          if (connection.state == State::Open) {
            handler.onData(ids[i], std::string_view(buffer.data(), static_cast<std::size_t>(n)));
          }
        } else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
          connection.dead = true;
        }
      }
    }
    for (std::size_t i = 0; i < extra_fds.size(); ++i) {
      if ((fds[1 + ids.size() + i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
        readable.push_back(extra_fds[i]);
      }
    }
    if ((fds[0].revents & POLLIN) != 0) {
      acceptAll(handler);
    }
  }
  finish(handler);
  return readable;
}

void TcpServer::finish(Handler& handler) {
  const auto now = std::chrono::steady_clock::now();
  std::vector<ConnectionId> closed;
  for (auto& [id, connection] : connections_) {
    if (connection.state == State::Closing && connection.out.empty() && !connection.dead) {
      ::shutdown(connection.fd, SHUT_WR);
      connection.state = State::Draining;
      connection.drain_until = now + kDrainTime;
    }
    if (connection.dead || (connection.state == State::Draining && now >= connection.drain_until)) {
      ::close(connection.fd);
      closed.push_back(id);
    }
  }
  for (const ConnectionId id : closed) {
    connections_.erase(id);
    handler.onClosed(id);
  }
}

bool TcpServer::idle() const {
  return std::all_of(connections_.begin(), connections_.end(), [](const auto& entry) {
    return entry.second.out.empty() && entry.second.state == State::Open;
  });
}

}  // namespace omni::refbox

#include "referee_bridge/refbox_client.hpp"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <utility>

namespace omni::referee_bridge {
namespace {

constexpr std::size_t kReadChunk = 64 * 1024;
constexpr std::size_t kMaxReadPerPoll = 4 * 1024 * 1024;

std::string errnoText(int err) { return std::strerror(err); }

}  // namespace

std::string Endpoint::text() const {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

std::optional<Endpoint> parseEndpoint(std::string_view text) {
  std::string_view host, port;
  if (!text.empty() && text.front() == '[') {
    const std::size_t close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') {
      return std::nullopt;
    }
    host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else {
    const std::size_t colon = text.rfind(':');
    if (colon == std::string_view::npos) return std::nullopt;
    host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (host.find(':') != std::string_view::npos) return std::nullopt;  // v6 needs brackets
  }
  if (host.empty() || port.empty()) return std::nullopt;
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (ec != std::errc() || end != port.data() + port.size() || value < 1 || value > 65535) {
    return std::nullopt;
  }
  return Endpoint{std::string(host), static_cast<std::uint16_t>(value)};
}

RefboxClient::RefboxClient(Endpoint endpoint, Backoff backoff)
    : endpoint_(std::move(endpoint)), backoff_(backoff) {}

RefboxClient::~RefboxClient() { closeSocket(); }

std::int64_t RefboxClient::nowNs() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

void RefboxClient::closeSocket() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  out_.clear();
}

std::uint16_t RefboxClient::localPort() const {
  if (state_ != State::Connected) return 0;
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return 0;
  if (addr.ss_family == AF_INET) return ntohs(reinterpret_cast<sockaddr_in*>(&addr)->sin_port);
  if (addr.ss_family == AF_INET6) return ntohs(reinterpret_cast<sockaddr_in6*>(&addr)->sin6_port);
  return 0;
}

void RefboxClient::fail(std::vector<ClientEvent>& events, std::string reason) {
  closeSocket();
  state_ = State::Waiting;
  next_attempt_ns_ = nowNs() + backoff_.failed();
  events.push_back({ClientEvent::Kind::ConnectFailed, {}, std::move(reason)});
}

void RefboxClient::lose(std::vector<ClientEvent>& events, std::string reason) {
  closeSocket();
  state_ = State::Waiting;
  const std::int64_t now = nowNs();
  next_attempt_ns_ = now + backoff_.lost(now);
  events.push_back({ClientEvent::Kind::Closed, {}, std::move(reason)});
}

void RefboxClient::becameConnected(std::vector<ClientEvent>& events) {
  state_ = State::Connected;
  ++connections_;
  backoff_.connected(nowNs());
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // small worldstate messages
  events.push_back({ClientEvent::Kind::Connected, {}, {}});
}

void RefboxClient::attempt(std::vector<ClientEvent>& events) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint_.port);
  const int rc = ::getaddrinfo(endpoint_.host.c_str(), port.c_str(), &hints, &found);
  if (rc != 0 || found == nullptr) {
    fail(events, std::string("cannot resolve ") + endpoint_.host + ": " + ::gai_strerror(rc));
    return;
  }
  fd_ = ::socket(found->ai_family, found->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                 found->ai_protocol);
  if (fd_ < 0) {
    const int err = errno;
    ::freeaddrinfo(found);
    fail(events, "socket: " + errnoText(err));
    return;
  }
  const int r = ::connect(fd_, found->ai_addr, found->ai_addrlen);
  const int err = errno;
  ::freeaddrinfo(found);
  if (r == 0) {
    becameConnected(events);
  } else if (err == EINPROGRESS) {
    state_ = State::Connecting;
  } else {
    fail(events, "connect: " + errnoText(err));
  }
}

void RefboxClient::finishConnect(std::vector<ClientEvent>& events) {
  int err = 0;
  socklen_t len = sizeof err;
  if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
  if (err != 0) {
    fail(events, "connect: " + errnoText(err));
    return;
  }
  becameConnected(events);
}

void RefboxClient::readAll(std::vector<ClientEvent>& events) {
  std::string data;
  std::array<char, kReadChunk> buffer;
  std::optional<std::string> closed;
  while (data.size() < kMaxReadPerPoll) {
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (n > 0) {
      data.append(buffer.data(), static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      closed = "closed by the referee box";
    } else if (errno == EINTR) {
      continue;
    } else if (errno != EAGAIN && errno != EWOULDBLOCK) {
      closed = "recv: " + errnoText(errno);
    }
    break;
  }
  if (!data.empty()) events.push_back({ClientEvent::Kind::Data, std::move(data), {}});
  if (closed) lose(events, std::move(*closed));
}

void RefboxClient::flush(std::vector<ClientEvent>& events) {
  while (!out_.empty()) {
    const ssize_t n = ::send(fd_, out_.data(), out_.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      out_.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    lose(events, "send: " + errnoText(errno));
    return;
  }
}

bool RefboxClient::send(std::string_view bytes) {
  if (state_ != State::Connected || out_.size() + bytes.size() > kMaxQueuedBytes) return false;
  out_.append(bytes);
  return true;
}

std::vector<ClientEvent> RefboxClient::poll(std::chrono::milliseconds max_wait, int wake_fd) {
  std::vector<ClientEvent> events;
  if (state_ == State::Waiting && nowNs() >= next_attempt_ns_) attempt(events);
  if (!events.empty()) {
    // A connect that finished or failed at once: report it before waiting.
    if (state_ == State::Connected) flush(events);
    return events;
  }

  std::int64_t wait_ns = std::max<std::int64_t>(0, max_wait.count()) * 1'000'000;
  if (state_ == State::Waiting)
    wait_ns = std::min(wait_ns, std::max<std::int64_t>(0, next_attempt_ns_ - nowNs()));
  std::array<pollfd, 2> fds{};
  nfds_t count = 0;
  if (fd_ >= 0) {
    short mask = 0;
    if (state_ == State::Connecting) mask = POLLOUT;
    if (state_ == State::Connected)
      mask = static_cast<short>(POLLIN | (out_.empty() ? 0 : POLLOUT));
    fds[count++] = pollfd{fd_, mask, 0};
  }
  if (wake_fd >= 0) fds[count++] = pollfd{wake_fd, POLLIN, 0};
  const int timeout_ms = static_cast<int>((wait_ns + 999'999) / 1'000'000);
  const int ready = ::poll(fds.data(), count, timeout_ms);
  if (ready <= 0 || fd_ < 0) return events;

  const short got = fds[0].revents;
  if (state_ == State::Connecting && got != 0) {
    finishConnect(events);
  } else if (state_ == State::Connected) {
    if (got & (POLLIN | POLLHUP | POLLERR)) readAll(events);
    if (state_ == State::Connected && !out_.empty()) flush(events);
  }
  return events;
}

}  // namespace omni::referee_bridge

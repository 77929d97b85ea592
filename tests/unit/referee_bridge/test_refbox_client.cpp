// Backoff, parseEndpoint and RefboxClient against a small TCP server in the test (real sockets
// on 127.0.0.1, an ephemeral port): connect, receive, send, the box closing, refused connects,
// reconnects.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "referee_bridge/backoff.hpp"
#include "referee_bridge/refbox_client.hpp"

namespace omni::referee_bridge {
namespace {

using namespace std::chrono_literals;
constexpr std::int64_t kMs = 1'000'000;

TEST(Backoff, DoublesUpToTheCap) {
  Backoff b(200 * kMs, 5000 * kMs);
  const std::int64_t expected[] = {200, 400, 800, 1600, 3200, 5000, 5000};
  for (const std::int64_t ms : expected) EXPECT_EQ(b.failed(), ms * kMs);
}

TEST(Backoff, OnlyAConnectionThatLastedResetsIt) {
  Backoff b(200 * kMs, 5000 * kMs);
  b.failed();
  b.failed();
  b.connected(0);
  EXPECT_EQ(b.lost(1000 * kMs), 800 * kMs);  // accepted and closed at once: keep backing off
  b.connected(10'000 * kMs);
  EXPECT_EQ(b.lost(20'000 * kMs), 200 * kMs);  // a real connection: start over
  EXPECT_EQ(b.failed(), 400 * kMs);
}

TEST(Backoff, RefusesBadDelays) {
  EXPECT_THROW(Backoff(0, 10), std::invalid_argument);
  EXPECT_THROW(Backoff(10, 5), std::invalid_argument);
}

TEST(Endpoint, Parsing) {
  auto e = parseEndpoint("127.0.0.1:28097");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->host, "127.0.0.1");
  EXPECT_EQ(e->port, 28097);
  e = parseEndpoint("[fe80::1]:1");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->host, "fe80::1");
  EXPECT_EQ(e->text(), "[fe80::1]:1");
  for (const char* bad : {"", "host", "host:", ":1", "host:0", "host:70000", "a:b", "::1:5",
                          "[::1]", "[::1]:", "host:12 "}) {
    EXPECT_FALSE(parseEndpoint(bad)) << bad;
  }
}

// A listening socket on 127.0.0.1; bound at once, listening only when told (until then a
// connect is refused).
class TestServer {
 public:
  explicit TestServer(bool listen_now = true) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    socklen_t len = sizeof addr;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
    port_ = ntohs(addr.sin_port);
    if (listen_now) listen();
  }
  ~TestServer() {
    for (const int c : clients_) ::close(c);
    ::close(fd_);
  }
  void listen() { EXPECT_EQ(::listen(fd_, 4), 0); }
  std::uint16_t port() const { return port_; }

  /// Accepts one connection (waits up to 5 s); its index, or -1.
  int accept() {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 5000) != 1) return -1;
    const int c = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) return -1;
    clients_.push_back(c);
    return static_cast<int>(clients_.size()) - 1;
  }
  void send(int client, const std::string& bytes) {
    ASSERT_EQ(::send(clients_[client], bytes.data(), bytes.size(), MSG_NOSIGNAL),
              static_cast<ssize_t>(bytes.size()));
  }
  /// Reads until `n` bytes arrived or the peer is quiet for 5 s.
  std::string receive(int client, std::size_t n) {
    std::string out;
    char buf[4096];
    while (out.size() < n) {
      pollfd p{clients_[client], POLLIN, 0};
      if (::poll(&p, 1, 5000) != 1) break;
      const ssize_t got = ::recv(clients_[client], buf, sizeof buf, 0);
      if (got <= 0) break;
      out.append(buf, static_cast<std::size_t>(got));
    }
    return out;
  }
  void close(int client) {
    ::close(clients_[client]);
    clients_[client] = -1;
  }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::vector<int> clients_;
};

// Polls until an event of `kind` (at most ~10 s of 20 ms polls); every event seen is kept.
bool pollUntil(RefboxClient& c, ClientEvent::Kind kind, std::vector<ClientEvent>& seen,
               int max_polls = 500) {
  for (int i = 0; i < max_polls; ++i) {
    for (ClientEvent& e : c.poll(20ms)) {
      const bool hit = e.kind == kind;
      seen.push_back(std::move(e));
      if (hit) return true;
    }
  }
  return false;
}

Endpoint local(std::uint16_t port) { return Endpoint{"127.0.0.1", port}; }

TEST(RefboxClient, ConnectsReceivesAndSends) {
  TestServer server;
  RefboxClient client(local(server.port()), Backoff(10 * kMs, 50 * kMs));
  std::vector<ClientEvent> seen;
  ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::Connected, seen));
  EXPECT_TRUE(client.connected());
  EXPECT_EQ(client.connections(), 1u);
  EXPECT_NE(client.localPort(), 0);
  const int peer = server.accept();
  ASSERT_GE(peer, 0);

  const std::string burst = std::string("{\"command\":\"STOP\"}") + '\0' + "{\"comm";
  server.send(peer, burst);
  std::string got;
  while (got.size() < burst.size()) {
    seen.clear();
    ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::Data, seen));
    got += seen.back().data;
  }
  EXPECT_EQ(got, burst);

  const std::string worldstate = std::string("{\"type\":\"worldstate\"}") + '\0';
  ASSERT_TRUE(client.send(worldstate));
  for (int i = 0; i < 5; ++i) client.poll(1ms);
  EXPECT_EQ(server.receive(peer, worldstate.size()), worldstate);
}

TEST(RefboxClient, TheBoxClosingIsReportedAndTheClientReconnects) {
  TestServer server;
  RefboxClient client(local(server.port()), Backoff(10 * kMs, 50 * kMs));
  std::vector<ClientEvent> seen;
  ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::Connected, seen));
  const int first = server.accept();
  ASSERT_GE(first, 0);
  server.send(first, std::string("{\"command\":\"RESET\"}") + '\0');
  server.close(first);  // as the RefBox after a RESET
  seen.clear();
  ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::Closed, seen));
  ASSERT_GE(seen.size(), 1u);
  if (seen.size() == 2) {  // the RESET came before the close, in order
    EXPECT_EQ(seen[0].kind, ClientEvent::Kind::Data);
    EXPECT_EQ(seen[0].data, std::string("{\"command\":\"RESET\"}") + '\0');
  }
  EXPECT_FALSE(client.connected());
  EXPECT_FALSE(client.send("x"));  // nothing is queued while disconnected
  seen.clear();
  ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::Connected, seen));
  EXPECT_EQ(client.connections(), 2u);
  EXPECT_GE(server.accept(), 0);
}

TEST(RefboxClient, ARefusedConnectIsRetriedUntilTheBoxListens) {
  TestServer server(/*listen_now=*/false);
  RefboxClient client(local(server.port()), Backoff(10 * kMs, 40 * kMs));
  std::vector<ClientEvent> seen;
  for (int failures = 0; failures < 3; ++failures) {
    ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::ConnectFailed, seen));
    EXPECT_FALSE(seen.back().reason.empty());
  }
  EXPECT_FALSE(client.connected());
  server.listen();
  seen.clear();
  ASSERT_TRUE(pollUntil(client, ClientEvent::Kind::Connected, seen));
  EXPECT_EQ(client.connections(), 1u);
}

}  // namespace
}  // namespace omni::referee_bridge

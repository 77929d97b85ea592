// The poll-based TCP server on loopback: accepts with the peer's address, bytes both ways, a
// close that first delivers everything queued (2 MB) and then ends the stream, the peer's close
// reported, extra fds reported readable, bad addresses and taken ports refused.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "tcp_server.hpp"

namespace omni::refbox {
namespace {

using std::chrono::milliseconds;

class Recorder : public TcpServer::Handler {
 public:
  void onAccept(TcpServer::ConnectionId id, const std::string& address) override {
    accepted[id] = address;
  }
  void onData(TcpServer::ConnectionId id, std::string_view bytes) override {
    data[id] += std::string(bytes);
  }
  void onClosed(TcpServer::ConnectionId id) override { closed.push_back(id); }

  std::map<TcpServer::ConnectionId, std::string> accepted;
  std::map<TcpServer::ConnectionId, std::string> data;
  std::vector<TcpServer::ConnectionId> closed;
};

// A blocking client socket with a receive timeout (a guard against a hang, not a measurement).
class Client {
 public:
  explicit Client(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
    timeval tv{5, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  ~Client() { ::close(fd_); }
  bool connected() const { return connected_; }
  void send(const std::string& s) {
    ASSERT_EQ(::send(fd_, s.data(), s.size(), 0), ssize_t(s.size()));
  }
  // Reads until `n` bytes arrived, the stream ended (eof = true) or the timeout hit.
  std::string read(std::size_t n, bool* eof = nullptr) {
    std::string out;
    char buffer[65536];
    while (out.size() < n) {
      const ssize_t got = ::recv(fd_, buffer, sizeof(buffer), 0);
      if (got <= 0) {
        if (eof != nullptr) {
          *eof = got == 0;
        }
        break;
      }
      out.append(buffer, static_cast<std::size_t>(got));
    }
    return out;
  }
  void close() {
    ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
  bool connected_ = false;
};

// Polls until `done` holds (at most `rounds` rounds of up to 20 ms: a guard against a hang).
bool pollUntil(TcpServer& server, Recorder& recorder, const std::function<bool()>& done,
               int rounds = 2000) {
  for (int i = 0; i < rounds && !done(); ++i) {
    server.pollOnce(recorder, milliseconds(20));
  }
  return done();
}

TEST(TcpServer, AcceptsAndCarriesBytesBothWays) {
  TcpServer server("127.0.0.1", 0);
  ASSERT_GT(server.port(), 0);
  Recorder recorder;
  Client client(server.port());
  ASSERT_TRUE(client.connected());
  ASSERT_TRUE(pollUntil(server, recorder, [&] { return recorder.accepted.size() == 1; }));
  const TcpServer::ConnectionId id = recorder.accepted.begin()->first;
  EXPECT_EQ(recorder.accepted[id], "127.0.0.1");
  client.send(std::string("hello\0world", 11));
  ASSERT_TRUE(pollUntil(server, recorder, [&] { return recorder.data[id].size() == 11; }));
  EXPECT_EQ(recorder.data[id], std::string("hello\0world", 11));
  server.send(id, "answer");
  EXPECT_EQ(client.read(6), "answer");
  EXPECT_EQ(server.connections(), 1U);
}

TEST(TcpServer, CloseDeliversEverythingQueuedThenEndsTheStream) {
  TcpServer server("127.0.0.1", 0);
  Recorder recorder;
  Client client(server.port());
  ASSERT_TRUE(pollUntil(server, recorder, [&] { return recorder.accepted.size() == 1; }));
  const TcpServer::ConnectionId id = recorder.accepted.begin()->first;
  // The client has sent bytes the server never reads: the close must still not reset.
  client.send("unread bytes from the client");
  std::string payload(2 * 1024 * 1024, 'x');
  payload.back() = 'E';
  server.send(id, payload);
  server.closeAfterFlush(id);
  server.send(id, "after close");  // ignored
  std::string got;
  bool eof = false;
  std::thread reader([&] { got = client.read(payload.size() + 100, &eof); });
  pollUntil(server, recorder, [&] { return !recorder.closed.empty(); });
  reader.join();
  EXPECT_EQ(got.size(), payload.size());
  EXPECT_EQ(got.back(), 'E');
  EXPECT_TRUE(eof);
  EXPECT_EQ(recorder.closed, std::vector<TcpServer::ConnectionId>{id});
  EXPECT_EQ(server.connections(), 0U);
  EXPECT_TRUE(server.idle());
}

TEST(TcpServer, ThePeersCloseIsReported) {
  TcpServer server("127.0.0.1", 0);
  Recorder recorder;
  Client client(server.port());
  ASSERT_TRUE(pollUntil(server, recorder, [&] { return recorder.accepted.size() == 1; }));
  client.close();
  ASSERT_TRUE(pollUntil(server, recorder, [&] { return recorder.closed.size() == 1; }));
  EXPECT_EQ(server.connections(), 0U);
}

TEST(TcpServer, ManyClients) {
  TcpServer server("127.0.0.1", 0);
  Recorder recorder;
  std::vector<std::unique_ptr<Client>> clients;
  for (int i = 0; i < 10; ++i) {
    clients.push_back(std::make_unique<Client>(server.port()));
  }
  ASSERT_TRUE(pollUntil(server, recorder, [&] { return recorder.accepted.size() == 10; }));
  for (const auto& [id, address] : recorder.accepted) {
    (void)address;
    server.send(id, "x");
  }
  for (const auto& c : clients) {
    EXPECT_EQ(c->read(1), "x");
  }
}

TEST(TcpServer, ExtraFdsAreReportedReadable) {
  TcpServer server("127.0.0.1", 0);
  Recorder recorder;
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const int extra[] = {fds[0]};
  EXPECT_TRUE(server.pollOnce(recorder, milliseconds(0), extra).empty());
  ASSERT_EQ(::write(fds[1], "1", 1), 1);
  EXPECT_EQ(server.pollOnce(recorder, milliseconds(1000), extra), std::vector<int>{fds[0]});
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(TcpServer, BadAddressesAndTakenPortsAreRefused) {
  EXPECT_THROW(TcpServer("not an address", 0), std::invalid_argument);
  EXPECT_THROW(TcpServer("127.0.0.1", 70000), std::invalid_argument);
  TcpServer first("127.0.0.1", 0);
  EXPECT_THROW(TcpServer("127.0.0.1", first.port()), std::system_error);
}

}  // namespace
}  // namespace omni::refbox

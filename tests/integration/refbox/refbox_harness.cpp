#include "refbox_harness.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

namespace omni::test {
namespace {

std::string shellQuoted(const std::string& arg) {
  std::string out = "'";
  for (const char c : arg) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

std::string uniqueBase(const char* what) {
  static std::atomic<int> counter{0};
  return ::testing::TempDir() + "omni_refbox_" + what + "_" + std::to_string(::getpid()) + "_" +
         std::to_string(counter++);
}

std::map<std::string, std::string> on(const DomainSlot& slot) {
  return {{"OMNI_DOMAIN_OFFSET", std::to_string(slot.offset())}};
}

}  // namespace

int refboxPort(const DomainSlot& slot, int k) { return 29000 + slot.offset() + k; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool waitUntil(const std::function<bool()>& done, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= until) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::string boxMessage(const std::string& command, const std::string& target, int robot) {
  std::string text = "{\n";
  if (robot != 0) {
    text += "  \"robotID\": " + std::to_string(robot) + ",\n";
  }
  text += "  \"command\": \"" + command + "\",\n  \"targetTeam\": \"" + target + "\"\n}";
  return text;
}

RefboxProcess::RefboxProcess(const DomainSlot& slot, int port, std::vector<std::string> args,
                             bool stdin_fifo)
    : base_(uniqueBase("box")),
      fifo_path_(base_ + ".fifo"),
      out_path_(base_ + ".out"),
      err_path_(base_ + ".err"),
      stats_path_(base_ + ".stats.json") {
  std::string command = "exec " + shellQuoted(OMNI_REFBOX_BIN) + " --port " + std::to_string(port) +
                        " --bind 127.0.0.1 --stats-json " + shellQuoted(stats_path_);
  if (stdin_fifo) {
    command += " --stdin";
  }
  for (const std::string& a : args) {
    command += " " + shellQuoted(a);
  }
  command += " >" + shellQuoted(out_path_);
  if (stdin_fifo) {
    ::unlink(fifo_path_.c_str());
    if (::mkfifo(fifo_path_.c_str(), 0600) != 0) {
      throw std::runtime_error("mkfifo " + fifo_path_);
    }
    command += " <" + shellQuoted(fifo_path_);
  }
  child_ = std::make_unique<ChildProcess>("/bin/sh", std::vector<std::string>{"-c", command},
                                          on(slot), err_path_);
  if (stdin_fifo) {
    // The shell opens the FIFO for reading; until then an open for writing fails with ENXIO.
    waitUntil([&] {
      fifo_fd_ = ::open(fifo_path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
      return fifo_fd_ >= 0;
    });
    if (fifo_fd_ < 0) {
      throw std::runtime_error("omni-refbox never opened its stdin FIFO");
    }
  }
}

RefboxProcess::~RefboxProcess() {
  if (fifo_fd_ >= 0) {
    ::close(fifo_fd_);
  }
  child_.reset();
  for (const std::string& p : {fifo_path_, out_path_, err_path_, stats_path_}) {
    ::unlink(p.c_str());
  }
}

void RefboxProcess::command(const std::string& line) {
  const std::string text = line + "\n";
  ASSERT_GE(fifo_fd_, 0);
  ASSERT_EQ(::write(fifo_fd_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
}

bool RefboxProcess::waitForStatus(const std::function<bool(const std::string&)>& ok) {
  return waitUntil(
      [&] {
        command("status");
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        // Only the latest status answer counts: it starts at its "side A:" line.
        const std::string text = out();
        const std::size_t last = text.rfind("side A:");
        return last != std::string::npos && ok(text.substr(last));
      },
      kGuard);
}

bool RefboxProcess::waitWelcomed(int n) {
  return waitForStatus([n](const std::string& status) {
    const std::regex welcomed(R"(side [AB]: 224\.16\.32\.\d+(:1)? \([^)]*\)\n)");
    const auto begin = std::sregex_iterator(status.begin(), status.end(), welcomed);
    return std::distance(begin, std::sregex_iterator()) >= n;
  });
}

std::optional<int> RefboxProcess::stop() { return child_->stop(SIGTERM, kGuard); }

std::optional<int> RefboxProcess::wait() { return child_->wait(kGuard); }

void RefboxProcess::kill() { child_->stop(SIGKILL, kGuard); }

nlohmann::json RefboxProcess::stats() const {
  const std::string text = readFile(stats_path_);
  return nlohmann::json::parse(text, nullptr, false);
}

RawClient::RawClient(int port) {
  waitUntil([&] {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0) {
      fd_ = fd;
      return true;
    }
    ::close(fd);
    return false;
  });
}

RawClient::~RawClient() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

void RawClient::send(const std::string& bytes) {
  ASSERT_TRUE(connected());
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    ASSERT_GT(n, 0) << "send failed: " << std::strerror(errno);
    sent += static_cast<std::size_t>(n);
  }
}

bool RawClient::fill() {
  if (eof_ || fd_ < 0) {
    return false;
  }
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(kGuard.count())) <= 0) {
    return false;
  }
  char chunk[65536];
  const ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
  if (n <= 0) {
    eof_ = true;
    return false;
  }
  buffer_.append(chunk, static_cast<std::size_t>(n));
  return true;
}

std::optional<std::string> RawClient::next() {
  while (buffer_.find('\0') == std::string::npos) {
    if (!fill()) {
      return std::nullopt;
    }
  }
  const std::size_t nul = buffer_.find('\0');
  std::string message = buffer_.substr(0, nul);
  buffer_.erase(0, nul + 1);
  return message;
}

bool RawClient::endsHere() {
  while (!eof_) {
    if (!fill()) {
      break;
    }
  }
  return eof_ && buffer_.empty();
}

BridgeProcess::BridgeProcess(const DomainSlot& slot, int team, int port)
    : err_path_(uniqueBase("bridge") + ".err") {
  child_ = std::make_unique<ChildProcess>(
      OMNI_REFEREE_BRIDGE_BIN,
      std::vector<std::string>{"--team", std::to_string(team), "--refbox",
                               "127.0.0.1:" + std::to_string(port), "--set",
                               "referee_bridge.reconnect_initial_ms=100", "--set",
                               "referee_bridge.reconnect_max_ms=500"},
      on(slot), err_path_);
}

BridgeProcess::~BridgeProcess() {
  child_.reset();
  ::unlink(err_path_.c_str());
}

std::optional<int> BridgeProcess::stop() { return child_->stop(SIGTERM, kGuard); }

RefereeWatch::RefereeWatch(const DomainSlot& slot, int team)
    : participant_(dds::teamDomain(team, slot.offset()), {.name = "refbox_test_watch"}),
      reader_(participant_, dds::TopicId::RefereeState, [this](StateReader& r) {
        std::vector<msg::RefereeState> taken = r.takeAll();
        const std::lock_guard<std::mutex> lock(mutex_);
        for (msg::RefereeState& s : taken) {
          samples_.push_back(std::move(s));
        }
      }) {}

std::optional<std::size_t> RefereeWatch::waitFor(
    const std::function<bool(const msg::RefereeState&)>& match, std::size_t from) {
  std::optional<std::size_t> found;
  waitUntil([&] {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = from; i < samples_.size(); ++i) {
      if (match(samples_[i])) {
        found = i;
        return true;
      }
    }
    return false;
  });
  return found;
}

std::vector<msg::RefereeState> RefereeWatch::samples() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}

std::size_t RefereeWatch::count() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return samples_.size();
}

}  // namespace omni::test

#include "tmc200/emulator_host.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <system_error>

namespace omni::hw::tmc200 {
namespace {

std::system_error hostError(const std::string& what, int error) {
  return std::system_error(error, std::generic_category(), "tmc200 emulator pty: " + what);
}

}  // namespace

EmulatorHost::EmulatorHost(EmulatorConfig config, EmulatorHostOptions options)
    : emulator_(std::move(config)), options_(std::move(options)) {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_ < 0) throw hostError("posix_openpt", errno);
  try {
    if (::grantpt(master_) != 0) throw hostError("grantpt", errno);
    if (::unlockpt(master_) != 0) throw hostError("unlockpt", errno);
    char name[128];
    if (::ptsname_r(master_, name, sizeof name) != 0) throw hostError("ptsname", errno);
    slave_path_ = name;
    slave_keepalive_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (slave_keepalive_ < 0) throw hostError("open " + slave_path_, errno);
    termios tio{};
    if (::tcgetattr(slave_keepalive_, &tio) != 0) throw hostError("tcgetattr", errno);
    ::cfmakeraw(&tio);
    ::cfsetispeed(&tio, B57600);
    ::cfsetospeed(&tio, B57600);
    if (::tcsetattr(slave_keepalive_, TCSANOW, &tio) != 0) throw hostError("tcsetattr", errno);
    if (!options_.symlink_path.empty()) {
      ::unlink(options_.symlink_path.c_str());
      if (::symlink(slave_path_.c_str(), options_.symlink_path.c_str()) != 0) {
        throw hostError("symlink " + options_.symlink_path, errno);
      }
    }
  } catch (...) {
    close();
    throw;
  }
}

EmulatorHost::~EmulatorHost() { close(); }

const std::string& EmulatorHost::path() const {
  return options_.symlink_path.empty() ? slave_path_ : options_.symlink_path;
}

void EmulatorHost::close() {
  if (master_ >= 0 && !options_.symlink_path.empty()) ::unlink(options_.symlink_path.c_str());
  if (slave_keepalive_ >= 0) ::close(slave_keepalive_);
  if (master_ >= 0) ::close(master_);
  slave_keepalive_ = master_ = -1;
}

std::size_t EmulatorHost::service(std::chrono::milliseconds wait) {
  if (master_ < 0) return 0;
  flushOutput();
  pollfd p{master_, POLLIN, 0};
  const int timeout = wait.count() < 0 ? 0 : static_cast<int>(std::min<long long>(wait.count(), 60000));
  int r;
  do {
    r = ::poll(&p, 1, timeout);
  } while (r < 0 && errno == EINTR);
  std::size_t total = 0;
  if (r > 0 && (p.revents & POLLIN) != 0) {
    char buf[1024];
    for (;;) {
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n > 0) {
        total += static_cast<std::size_t>(n);
        emulator_.receive(std::string_view(buf, static_cast<std::size_t>(n)));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      break;  // EAGAIN, or EIO while no client has the slave open
    }
  }
  counters_.bytes_read += total;
  output_ += emulator_.takeOutput();
  flushOutput();
  return total;
}

void EmulatorHost::advance(std::chrono::nanoseconds dt) {
  emulator_.advance(dt);
  output_ += emulator_.takeOutput();
  flushOutput();
}

void EmulatorHost::flushOutput() {
  if (master_ < 0) {
    output_.clear();
    return;
  }
  while (!output_.empty()) {
    const ssize_t n = ::write(master_, output_.data(), output_.size());
    if (n > 0) {
      counters_.bytes_written += static_cast<std::uint64_t>(n);
      output_.erase(0, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    break;
  }
  if (output_.size() > options_.max_pending_output) {
    const std::size_t drop = output_.size() - options_.max_pending_output;
    counters_.bytes_dropped += drop;
    output_.erase(0, drop);
  }
}

void EmulatorHost::runRealtime(const std::function<bool()>& keep_running) {
  using clock = std::chrono::steady_clock;
  const auto step = std::chrono::duration_cast<std::chrono::milliseconds>(emulator_.config().physics_step);
  const std::chrono::milliseconds wait = step.count() < 1 ? std::chrono::milliseconds(1) : step;
  auto last = clock::now();
  while (keep_running() && isOpen()) {
    service(wait);
    const auto now = clock::now();
    advance(now - last);
    last = now;
  }
}

}  // namespace omni::hw::tmc200

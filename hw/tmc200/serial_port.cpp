#include "tmc200/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <system_error>

namespace omni::hw::tmc200 {
namespace {

speed_t speedFor(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    default: return B0;
  }
}

std::system_error portError(const std::string& path, const std::string& what, int error) {
  return std::system_error(error, std::generic_category(), "serial " + path + ": " + what);
}

int pollTimeout(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count();
  if (ms < 0) return 0;
  return ms > 60000 ? 60000 : static_cast<int>(ms);
}

}  // namespace

SerialPort::SerialPort(std::string path, int baud) : path_(std::move(path)), baud_(baud) {
  if (path_.empty()) throw std::invalid_argument("SerialPort: path must not be empty");
  if (speedFor(baud) == B0) {
    throw std::invalid_argument("SerialPort: baud must be 9600, 19200, 38400, 57600, 115200 or "
                                "230400, got " + std::to_string(baud));
  }
}

SerialPort::~SerialPort() { close(); }

void SerialPort::fail(const std::string& what, int error) {
  close();
  throw portError(path_, what, error);
}

void SerialPort::requireOpen(const char* what) const {
  if (fd_ < 0) throw portError(path_, std::string(what) + " on a closed port", EBADF);
}

void SerialPort::open() {
  close();
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw portError(path_, "open", errno);
  fd_ = fd;
  if (!::isatty(fd_)) fail("not a terminal device", ENOTTY);
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) fail("tcgetattr", errno);
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  // VMIN 1 with O_NONBLOCK: read() reports "no data" as EAGAIN and end of file as 0.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  const speed_t speed = speedFor(baud_);
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0) fail("cfsetspeed", errno);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) fail("tcsetattr", errno);
}

void SerialPort::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void SerialPort::write(std::string_view bytes, std::chrono::milliseconds timeout) {
  requireOpen("write");
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) fail("write", errno);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) fail("write timed out", ETIMEDOUT);
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, pollTimeout(left));
    if (r < 0 && errno != EINTR) fail("poll", errno);
    if (r > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) fail("hung up", EPIPE);
  }
}

bool SerialPort::waitReadable(std::chrono::milliseconds timeout) {
  requireOpen("poll");
  pollfd p{fd_, POLLIN, 0};
  int r;
  do {
    r = ::poll(&p, 1, pollTimeout(timeout));
  } while (r < 0 && errno == EINTR);
  if (r < 0) fail("poll", errno);
  return r > 0;
}

std::string SerialPort::readAvailable() {
  requireOpen("read");
  std::string out;
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      if (!out.empty()) return out;  // report the hang-up with the next read
      fail("closed by the other end", EPIPE);
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) break;
    if (!out.empty()) return out;
    fail("read", errno);
  }
  if (out.empty()) {
    // No data: a hung-up line says so only through poll().
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0 &&
        (p.revents & POLLIN) == 0) {
      fail("hung up", EPIPE);
    }
  }
  return out;
}

std::size_t SerialPort::flushInput() {
  if (fd_ < 0) return 0;
  // Reading rather than tcflush() so the discarded bytes can be counted.
  std::size_t discarded = 0;
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      discarded += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return discarded;
  }
}

}  // namespace omni::hw::tmc200

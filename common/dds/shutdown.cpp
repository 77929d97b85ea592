#include "dds/shutdown.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <stdexcept>
#include <system_error>

namespace omni::dds {
namespace {

// Process-wide by nature: a signal handler cannot reach an object. Only lock-free atomics and a
// file descriptor are touched from the handler.
std::atomic<bool> g_installed{false};
std::atomic<bool> g_requested{false};
std::atomic<int> g_signal{0};
std::atomic<int> g_eventfd{-1};
struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

void notify() noexcept {
  const int fd = g_eventfd.load();
  if (fd >= 0) {
    const std::uint64_t one = 1;
    // The eventfd counter cannot overflow from a handful of writes; a failed write changes
    // nothing, the flag is already set.
    [[maybe_unused]] const ssize_t n = ::write(fd, &one, sizeof one);
  }
}

extern "C" void onSignal(int signal) {
  if (g_requested.exchange(true)) {
    ::_exit(128 + signal);
  }
  g_signal.store(signal);
  notify();
}

}  // namespace

ShutdownSignal::ShutdownSignal() {
  if (g_installed.exchange(true)) {
    throw std::logic_error("only one ShutdownSignal may exist at a time");
  }
  const int fd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (fd < 0) {
    g_installed.store(false);
    throw std::system_error(errno, std::generic_category(), "eventfd");
  }
  g_requested.store(false);
  g_signal.store(0);
  g_eventfd.store(fd);

  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  if (::sigaction(SIGINT, &action, &g_previous_int) != 0 ||
      ::sigaction(SIGTERM, &action, &g_previous_term) != 0) {
    const int error = errno;
    ::sigaction(SIGINT, &g_previous_int, nullptr);
    g_eventfd.store(-1);
    ::close(fd);
    g_installed.store(false);
    throw std::system_error(error, std::generic_category(), "sigaction");
  }
}

ShutdownSignal::~ShutdownSignal() {
  ::sigaction(SIGINT, &g_previous_int, nullptr);
  ::sigaction(SIGTERM, &g_previous_term, nullptr);
  const int fd = g_eventfd.exchange(-1);
  if (fd >= 0) {
    ::close(fd);
  }
  g_installed.store(false);
}

bool ShutdownSignal::requested() const noexcept { return g_requested.load(); }

int ShutdownSignal::signalNumber() const noexcept { return g_signal.load(); }

bool ShutdownSignal::waitFor(std::chrono::nanoseconds timeout) const {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!requested()) {
    const auto left =
        std::chrono::ceil<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      break;
    }
    pollfd entry{g_eventfd.load(), POLLIN, 0};
    const int timeout_ms = left.count() > 1000000 ? 1000000 : static_cast<int>(left.count());
    if (::poll(&entry, 1, timeout_ms) < 0 && errno != EINTR) {
      throw std::system_error(errno, std::generic_category(), "poll");
    }
  }
  return requested();
}

void ShutdownSignal::wait() const {
  while (!waitFor(std::chrono::hours(1))) {
  }
}

void ShutdownSignal::request() noexcept {
  g_requested.store(true);
  notify();
}

int ShutdownSignal::fd() const noexcept { return g_eventfd.load(); }

}  // namespace omni::dds

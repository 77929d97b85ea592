#include "fast_getrusage.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>

namespace omni::bench {
namespace {
// Process-wide by nature: it stands for the libc function this file replaces.
std::atomic<bool> g_enabled{false};
}  // namespace

void enableFastGetrusage(bool enabled) { g_enabled.store(enabled, std::memory_order_relaxed); }
bool fastGetrusageEnabled() { return g_enabled.load(std::memory_order_relaxed); }

}  // namespace omni::bench

// Interposes libc's getrusage for the whole process (see fast_getrusage.hpp).
extern "C" int getrusage(int who, struct rusage* usage) noexcept {
  if (omni::bench::fastGetrusageEnabled() && who == RUSAGE_SELF && usage != nullptr) {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    *usage = rusage{};
    usage->ru_utime.tv_sec = now.tv_sec;
    usage->ru_utime.tv_usec = now.tv_nsec / 1000;
    return 0;
  }
  return static_cast<int>(syscall(SYS_getrusage, who, usage));
}

#include "support/domain_slot.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "dds/domains.hpp"

namespace omni::test {

DomainSlot::DomainSlot(std::chrono::milliseconds timeout) {
  constexpr int kSlots = dds::kMaxDomainOffset / dds::kDomainsPerOffset;
  // Start at a pid-dependent slot so that concurrent processes rarely contend for one lock;
  // OMNI_TEST_SLOT=n starts at slot n (offset 19 n), to attach omni-topic to a running test.
  int first = static_cast<int>(::getpid() % kSlots);
  if (const char* wanted = std::getenv("OMNI_TEST_SLOT")) first = (std::atoi(wanted) - 1 + kSlots) % kSlots;
  const auto until = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    for (int i = 0; i < kSlots; ++i) {
      const int slot = 1 + (first + i) % kSlots;
      const std::string path = "/tmp/omni-dds-slot-" + std::to_string(slot) + ".lock";
      const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) {
        continue;
      }
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fd_ = fd;
        offset_ = slot * dds::kDomainsPerOffset;
        return;
      }
      ::close(fd);
    }
    if (std::chrono::steady_clock::now() >= until) {
      throw std::runtime_error("no free DDS test domain slot in /tmp/omni-dds-slot-*.lock");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

DomainSlot::~DomainSlot() {
  if (fd_ >= 0) {
    ::close(fd_);  // releases the flock
  }
}

}  // namespace omni::test

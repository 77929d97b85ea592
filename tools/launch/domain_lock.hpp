#pragma once
// Holds the lock of a block of DDS domain ids while a launcher (omni-match) uses it: the same
// /tmp/omni-dds-slot-<n>.lock files the integration tests take (tests/integration/support/
// domain_slot.hpp, n = offset / kDomainsPerOffset), so a match never shares its domains with a
// test or with another match. The lock dies with the process.

#include <string>
#include <vector>

namespace omni::tools {

class DomainLock {
 public:
  /// Locks every slot the block at `domain_offset` overlaps (lock files in `dir`). Throws
  /// std::runtime_error naming the lock file when another process holds one.
  explicit DomainLock(int domain_offset, const std::string& dir = "/tmp");
  ~DomainLock();
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;

  /// The lock file of slot `slot`.
  static std::string lockPath(int slot, const std::string& dir = "/tmp");

 private:
  std::vector<int> fds_;
};

}  // namespace omni::tools

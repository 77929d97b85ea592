#pragma once
// A block of DDS domain ids that no other test on this host uses at the same time.

#include <chrono>

namespace omni::test {

/// Reserves one domain offset (a block of omni::dds::kDomainsPerOffset ids, see
/// common/dds/domains.hpp) for the lifetime of the object, by holding an exclusive flock on
/// /tmp/omni-dds-slot-<n>.lock. Offset 0 (deployment) is never handed out; the slots are the
/// multiples of kDomainsPerOffset from 1 up to kMaxDomainOffset, so concurrent test processes
/// (ctest -j, several developers on one machine) always get disjoint ids. The lock dies with the
/// process, so a crashed test frees its slot.
class DomainSlot {
 public:
  /// Takes the first free slot, retrying until `timeout`; throws std::runtime_error if every
  /// slot stays taken.
  explicit DomainSlot(std::chrono::milliseconds timeout = std::chrono::seconds(20));
  ~DomainSlot();
  DomainSlot(const DomainSlot&) = delete;
  DomainSlot& operator=(const DomainSlot&) = delete;

  /// The domain offset to pass to omni::dds::robotDomain() etc. (and as OMNI_DOMAIN_OFFSET).
  int offset() const { return offset_; }

 private:
  int fd_ = -1;
  int offset_ = 0;
};

}  // namespace omni::test

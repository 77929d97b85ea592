#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "domain_lock.hpp"

namespace omni::tools {
namespace {

std::string lockDir() {
  const auto dir = std::filesystem::temp_directory_path() / "omni_domain_lock_test";
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(DomainLock, UsesTheTestsSlotFiles) {
  // tests/integration/support/domain_slot.cpp: /tmp/omni-dds-slot-<offset / 19>.lock
  EXPECT_EQ(DomainLock::lockPath(3), "/tmp/omni-dds-slot-3.lock");
}

TEST(DomainLock, AnOffsetInUseIsRefusedUntilItsHolderEnds) {
  const std::string dir = lockDir();
  {
    DomainLock first(38, dir);  // slot 2
    EXPECT_THROW(DomainLock(38, dir), std::runtime_error);
    EXPECT_THROW(DomainLock(40, dir), std::runtime_error);  // overlaps slots 2 and 3
    DomainLock other(19, dir);                              // slot 1 is free
  }
  EXPECT_NO_THROW(DomainLock(38, dir));
  EXPECT_NO_THROW(DomainLock(0, dir));
}

}  // namespace
}  // namespace omni::tools

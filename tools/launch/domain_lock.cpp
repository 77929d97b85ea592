#include "domain_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <stdexcept>

#include "dds/domains.hpp"

namespace omni::tools {

std::string DomainLock::lockPath(int slot, const std::string& dir) {
  return dir + "/omni-dds-slot-" + std::to_string(slot) + ".lock";
}

DomainLock::DomainLock(int offset, const std::string& dir) {
  const int first = offset / dds::kDomainsPerOffset;
  const int last = (offset + dds::kDomainsPerOffset - 1) / dds::kDomainsPerOffset;
  for (int slot = first; slot <= last; ++slot) {
    const std::string path = lockPath(slot, dir);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw std::runtime_error("cannot open " + path);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      for (int held : fds_) ::close(held);
      throw std::runtime_error("DDS domain offset " + std::to_string(offset) +
                               " is in use by another match or test (" + path + "); choose another --offset");
    }
    fds_.push_back(fd);
  }
}

DomainLock::~DomainLock() {
  for (int fd : fds_) ::close(fd);
}

}  // namespace omni::tools

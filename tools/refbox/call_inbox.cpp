#include "call_inbox.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <system_error>

namespace omni::refbox {

CallInbox::CallInbox() : fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  if (fd_ < 0) {
    throw std::system_error(errno, std::generic_category(), "eventfd");
  }
}

CallInbox::~CallInbox() { ::close(fd_); }

void CallInbox::push(std::vector<msg::ArbiterCall> calls) {
  if (calls.empty()) {
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    for (msg::ArbiterCall& call : calls) {
      calls_.push_back(std::move(call));
    }
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(fd_, &one, sizeof(one));
}

std::vector<msg::ArbiterCall> CallInbox::takeAll() {
  std::uint64_t count = 0;
  [[maybe_unused]] const ssize_t n = ::read(fd_, &count, sizeof(count));
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<msg::ArbiterCall> out = std::move(calls_);
  calls_.clear();
  return out;
}

}  // namespace omni::refbox

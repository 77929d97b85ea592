#pragma once
// The hand-over of arbiter calls from the DDS reader's thread to the box's poll loop: a locked
// queue plus an eventfd that is readable while calls wait, so the loop can poll it with its
// sockets.

#include <mutex>
#include <vector>

#include "msg/match.h"

namespace omni::refbox {

class CallInbox {
 public:
  /// Throws std::system_error when the eventfd cannot be made.
  CallInbox();
  ~CallInbox();
  CallInbox(const CallInbox&) = delete;
  CallInbox& operator=(const CallInbox&) = delete;

  /// Adds calls (any thread).
  void push(std::vector<msg::ArbiterCall> calls);
  /// Takes every waiting call, oldest first, and clears the fd's readiness.
  std::vector<msg::ArbiterCall> takeAll();
  /// Readable while calls wait.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  std::mutex mutex_;
  std::vector<msg::ArbiterCall> calls_;
};

}  // namespace omni::refbox

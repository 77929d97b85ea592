#pragma once
// The integration tests use the stack's child-process class (common/process).
#include "process/child_process.hpp"

namespace omni::test {
using process::ChildProcess;
using process::describeStatus;
using process::exitedWith;
}  // namespace omni::test

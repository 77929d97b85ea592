// omni_topic_test_writer: the writer process of test_topic_tool.
//
//   omni_topic_test_writer <rate-hz>
//
// On robot domain (team 0, robot 1) at OMNI_DOMAIN_OFFSET, as participant "topic_test_writer":
// writes one referee/state at start (reliable, transient local) and then robot/odometry at
// <rate-hz>, sample k (k = 1, 2, ...) holding values that are a function of k (see
// odometrySample), until SIGINT or SIGTERM; then exits 0. It also ends when its parent dies.

#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>

#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "msg/odometryPubSubTypes.h"
#include "msg/refereePubSubTypes.h"
#include "topic_test_values.hpp"

namespace omni::test {
namespace {

int writeUntilStopped(double rate_hz) {
  dds::ShutdownSignal shutdown;
  dds::Participant participant(dds::robotDomain(0, 1), {.name = kTestWriterName});
  dds::Writer<msg::RefereeState, msg::RefereeStatePubSubType> referee(participant,
                                                                      dds::TopicId::RefereeState);
  dds::Writer<msg::Odometry, msg::OdometryPubSubType> odometry(participant, dds::TopicId::Odometry);
  referee.write(refereeSample());
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  auto next = std::chrono::steady_clock::now();
  for (std::uint32_t k = 1; !shutdown.requested(); ++k) {
    odometry.write(odometrySample(k));
    next += period;
    shutdown.waitFor(next - std::chrono::steady_clock::now());
  }
  return 0;
}

}  // namespace
}  // namespace omni::test

int main(int argc, char** argv) {
  // The test that started it may die without stopping it: the kernel then sends SIGTERM.
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() == 1) {
    return 1;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <rate-hz>\n", argv[0]);
    return 2;
  }
  try {
    return omni::test::writeUntilStopped(std::stod(argv[1]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omni_topic_test_writer: %s\n", e.what());
    return 1;
  }
}

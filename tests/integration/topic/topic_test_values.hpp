#pragma once
// The samples omni_topic_test_writer writes, shared with the test that checks what omni-topic
// printed of them.

#include <cstdint>

#include "msg/odometry.h"
#include "msg/referee.h"

namespace omni::test {

inline constexpr const char* kTestWriterName = "topic_test_writer";

/// The k-th odometry sample (k >= 1).
inline msg::Odometry odometrySample(std::uint32_t k) {
  msg::Odometry m;
  m.robot(1);
  m.seq(k);
  m.stamp_ns(std::int64_t{k} * 50'000'000);
  m.interval_ns(50'000'000);
  m.wheel_speeds({0.5, -0.25, 0.001 * k});
  msg::Pose2D increment;
  increment.x(0.01 * k);
  increment.y(-0.002);
  increment.theta(0.125);
  m.increment(increment);
  return m;
}

/// The referee state written once at start.
inline msg::RefereeState refereeSample() {
  msg::RefereeState m;
  m.stamp_ns(123'000'000);
  m.stage(msg::STAGE_FIRST_HALF);
  m.last_command(msg::COMMAND_KICKOFF);
  m.command_target_team(1);
  m.score({2, 1});
  m.set_piece_owner(1);
  m.set_piece(msg::COMMAND_KICKOFF);
  m.command_counter(7);
  return m;
}

}  // namespace omni::test

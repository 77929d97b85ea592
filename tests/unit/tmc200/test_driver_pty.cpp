// The driver against the emulated board over a real pseudo-terminal: initialisation, normal
// cycles, line faults, a board reset, the port going away, the watchdog, kicking, NaN.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/kinematics/three_wheel.hpp"
#include "tmc200/odometry.hpp"
#include "tmc200_rig.hpp"

namespace omni::hw::tmc200 {
namespace {

using namespace std::chrono_literals;
using testing::Rig;
using testing::TempDir;

std::vector<std::string> linesSince(const Tmc200Emulator& board, std::size_t count_before) {
  const auto& all = board.receivedLines();
  const std::size_t received = board.counters().lines_received;
  const std::size_t fresh = static_cast<std::size_t>(received - count_before);
  std::vector<std::string> out;
  const std::size_t start = all.size() > fresh ? all.size() - fresh : 0;
  for (std::size_t i = start; i < all.size(); ++i) out.push_back(all[i]);
  return out;
}

void expectTracking(const Tmc200Emulator& board, const Eigen::Vector3d& wheels, double tol) {
  const auto w = board.wheelSpeeds();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w[i], wheels(i), tol) << "wheel " << i + 1;
}

TEST(Tmc200DriverPty, InitSendsTheDocumentedSequence) {
  Rig rig;
  ASSERT_TRUE(rig.runUntilRunning());
  const std::vector<std::string> expected = {
      "SMODE 2",               "SMODE 2",          "SSEND 3",          "SENCO M1 1000 8200 14",
      "SVREG M1 25 120 0",     "SCLIM M1 717 358", "SENCO M2 1000 8200 14", "SVREG M2 25 120 0",
      "SCLIM M2 717 358",      "SENCO M3 1000 8200 14", "SVREG M3 25 120 0", "SCLIM M3 717 358",
      "SMZNM 25",              "SP1L 0"};
  const auto& got = rig.board().receivedLines();
  ASSERT_GE(got.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "line " << i;
  EXPECT_EQ(rig.board().mode(), 2);
  EXPECT_EQ(rig.board().sendLevel(), 3);
  EXPECT_TRUE(rig.board().configured());
  EXPECT_EQ(rig.board().watchdogTicks(), 25);
  EXPECT_TRUE(rig.driver().status().watchdog_active);
  EXPECT_EQ(rig.driver().counters().reinits, 0u);
  EXPECT_EQ(rig.driver().counters().init_failures, 0u);
}

TEST(Tmc200DriverPty, SetPointsReachTheWheelsAndFeedbackComesBack) {
  Rig rig;
  ASSERT_TRUE(rig.runUntilRunning());
  const auto g = core::RobotGeometry::fieldPlayer();
  const Eigen::Vector3d v(0.5, 0.2, 0.5);
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(g, v);
  rig.drive(wheels, 1.5);
  EXPECT_FALSE(rig.driver().latestFeedback()->raw.supply_ticks) << "SSEND 3 has no UB";
  expectTracking(rig.board(), wheels, 0.02);
  // One second of odometry at steady speed equals the exact arc of v.
  core::Pose2 pose;
  Nanos covered{0};
  int feedback = 0;
  const std::uint64_t rx_before = rig.driver().counters().bytes_received;
  const std::uint64_t tx_before = rig.driver().counters().bytes_sent;
  for (int i = 0; i < 50; ++i) {
    const CycleResult r = rig.cycle(wheels);
    ASSERT_TRUE(r.setpoint_sent);
    pose = pose.compose(r.odometry_increment);
    covered += r.odometry_interval;
    feedback += r.new_feedback;
    ASSERT_TRUE(r.feedback);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.feedback->wheel_speeds_mps(k), wheels(k), 0.02);
  }
  EXPECT_EQ(feedback, 50);
  EXPECT_EQ(covered, 1s);
  const core::Pose2 expected = poseIncrement(v, 1.0);
  EXPECT_NEAR(pose.x, expected.x, 0.01);
  EXPECT_NEAR(pose.y, expected.y, 0.01);
  EXPECT_NEAR(pose.theta, expected.theta, 0.01);
  const DriverStatus& s = rig.driver().status();
  EXPECT_EQ(s.state, DriverState::kRunning);
  EXPECT_EQ(s.counters.unanswered, 0u);
  EXPECT_EQ(s.counters.garbled_lines, 0u);
  EXPECT_EQ(s.counters.unexpected_answers, 0u);
  ASSERT_TRUE(s.battery_voltage);
  EXPECT_NEAR(*s.battery_voltage, rig.board().batteryVoltage(), 0.05);
  ASSERT_TRUE(s.winding_temperatures_c);
  EXPECT_EQ(rig.driver().pendingCommands(), 0u);
  (void)rx_before;
  (void)tx_before;
}

// 57,600 baud 8N1 carries 5760 bytes/s, 115 bytes per 20 ms cycle in each direction.
double bytesPerCycle(int send_level, const Eigen::Vector3d& wheels, bool downlink) {
  DriverConfig cfg;
  cfg.send_level = send_level;
  Rig rig(cfg);
  EXPECT_TRUE(rig.runUntilRunning());
  rig.drive(wheels, 1.0);
  const DriverCounters before = rig.driver().counters();
  rig.drive(wheels, 2.0);  // two status polls included
  const DriverCounters& after = rig.driver().counters();
  return downlink ? double(after.bytes_received - before.bytes_received) / 100.0
                  : double(after.bytes_sent - before.bytes_sent) / 100.0;
}

TEST(Tmc200DriverPty, ByteBudgetAtFiftyCyclesPerSecond) {
  const Eigen::Vector3d top(1.9, -1.9, 1.9), mid(0.9, -0.6, 0.05);
  const double level3 = bytesPerCycle(3, top, true), level5 = bytesPerCycle(5, top, true);
  const double level5_mid = bytesPerCycle(5, mid, true), uplink = bytesPerCycle(3, top, false);
  RecordProperty("downlink_bytes_per_cycle_ssend3_full_speed", std::to_string(level3));
  RecordProperty("downlink_bytes_per_cycle_ssend5_full_speed", std::to_string(level5));
  RecordProperty("downlink_bytes_per_cycle_ssend5_mid_speed", std::to_string(level5_mid));
  RecordProperty("uplink_bytes_per_cycle", std::to_string(uplink));
  EXPECT_LT(level3, 0.6 * 115.2) << "the default leaves a wide margin";
  EXPECT_LT(uplink, 0.25 * 115.2);
  EXPECT_GT(level5, 0.8 * 115.2) << "SSEND 5 nearly fills the line";
  // The widest SSEND 5 line with TEM/SS does not fit in one cycle at all.
  FeedbackAnswer widest;
  widest.velocity = widest.current = widest.pwm = std::array<int, 3>{-1024, -1024, -1024};
  widest.counter = 255;
  widest.cycle_time = 20;
  widest.distance = {-2733, -2733, -2733};  // full speed: 8200 rpm · 1000 steps · 20 ms
  widest.power_stage_errors = 255;
  widest.supply_ticks = 1023;
  widest.temperature = std::array<int, 3>{155, 155, 155};
  widest.cutout_flags = 7;
  EXPECT_GT(encodeAnswer(widest).size() + 2, 115u);
}

TEST(Tmc200DriverPty, AGarbledAnswerIsCountedAndTheNextCycleIsNormal) {
  Rig rig;
  ASSERT_TRUE(rig.runUntilRunning());
  const Eigen::Vector3d wheels(0.4, -0.4, 0.0);
  rig.drive(wheels, 0.5);
  rig.board().injectFault(Fault::kGarbleAnswer);
  rig.drive(wheels, 0.5);
  const DriverCounters& c = rig.driver().counters();
  EXPECT_EQ(c.garbled_lines, 1u);
  EXPECT_EQ(c.unanswered, 0u) << "the garbled line was the answer";
  EXPECT_EQ(c.reinits, 0u);
  EXPECT_EQ(rig.driver().state(), DriverState::kRunning);
  EXPECT_EQ(rig.driver().pendingCommands(), 0u);
  const CycleResult r = rig.cycle(wheels);
  ASSERT_TRUE(r.feedback);
  EXPECT_NEAR(r.feedback->wheel_speeds_mps(0), 0.4, 0.02);
}

TEST(Tmc200DriverPty, AMissingAnswerIsDetectedAtTheNextStatusPoll) {
  DriverConfig cfg;
  cfg.status_poll_interval = 200ms;
  Rig rig(cfg);
  ASSERT_TRUE(rig.runUntilRunning());
  const Eigen::Vector3d wheels(0.3, 0.3, 0.3);
  rig.drive(wheels, 0.5);
  rig.board().injectFault(Fault::kDropAnswer);
  rig.drive(wheels, 0.5);
  const DriverCounters& c = rig.driver().counters();
  EXPECT_EQ(c.unanswered, 1u);
  EXPECT_EQ(rig.board().counters().answers_dropped, 1u);
  EXPECT_EQ(c.reinits, 0u);
  EXPECT_EQ(rig.driver().state(), DriverState::kRunning);
  EXPECT_EQ(rig.driver().pendingCommands(), 0u) << "resynchronised";
  expectTracking(rig.board(), wheels, 0.02);
}

TEST(Tmc200DriverPty, ABoardResetMidRunIsFollowedByReinitAndTheWheelsResume) {
  Rig rig;
  ASSERT_TRUE(rig.runUntilRunning());
  const Eigen::Vector3d wheels(0.8, -0.6, 0.2);
  rig.drive(wheels, 1.0);
  expectTracking(rig.board(), wheels, 0.02);
  rig.board().reset();
  EXPECT_FALSE(rig.board().configured());
  rig.drive(wheels, 2.0);
  const DriverCounters& c = rig.driver().counters();
  EXPECT_EQ(c.reinits, 1u);
  EXPECT_GE(c.level_mismatches, 1u);
  EXPECT_EQ(rig.driver().state(), DriverState::kRunning);
  EXPECT_EQ(rig.board().mode(), 2);
  EXPECT_EQ(rig.board().sendLevel(), 3);
  EXPECT_TRUE(rig.board().configured());
  expectTracking(rig.board(), wheels, 0.02);
}

TEST(Tmc200DriverPty, AResetBoardIsAlsoFoundByTheModeCheck) {
  // A firmware whose power-on SSEND equals the configured one: only GMODE can tell.
  EmulatorConfig ec;
  ec.power_on_send_level = 3;
  DriverConfig dc;
  dc.status_poll_interval = 300ms;
  Rig rig(dc, ec);
  ASSERT_TRUE(rig.runUntilRunning());
  rig.drive(Eigen::Vector3d(0.5, 0.5, 0.5), 0.5);
  rig.board().reset();
  rig.drive(Eigen::Vector3d(0.5, 0.5, 0.5), 1.5);
  EXPECT_EQ(rig.driver().counters().reinits, 1u);
  EXPECT_EQ(rig.driver().counters().level_mismatches, 0u);
  EXPECT_EQ(rig.board().mode(), 2);
  expectTracking(rig.board(), Eigen::Vector3d(0.5, 0.5, 0.5), 0.02);
}

TEST(Tmc200DriverPty, ThePortGoingAwayIsAClearErrorRetriedWithBackoff) {
  TempDir dir;
  EmulatorHostOptions ho;
  ho.symlink_path = dir.file("tmc200");
  Rig rig({}, {}, ho);
  ASSERT_TRUE(rig.runUntilRunning());
  rig.drive(Eigen::Vector3d(0.3, 0.3, 0.3), 0.2);
  rig.unplug();
  std::vector<Nanos> attempts;
  std::uint64_t seen = rig.driver().counters().open_attempts;
  for (int i = 0; i < 250; ++i) {  // 5 s
    const CycleResult r = rig.cycle(Eigen::Vector3d(0.3, 0.3, 0.3));
    EXPECT_FALSE(r.setpoint_sent);
    if (rig.driver().counters().open_attempts != seen) {
      seen = rig.driver().counters().open_attempts;
      attempts.push_back(rig.now() - 20ms);
    }
  }
  const DriverStatus& s = rig.driver().status();
  EXPECT_EQ(s.state, DriverState::kDisconnected);
  EXPECT_FALSE(s.port_open);
  EXPECT_GE(s.counters.port_errors, 1u);
  EXPECT_NE(s.last_error.find(ho.symlink_path), std::string::npos) << s.last_error;
  EXPECT_NE(s.last_error.find("No such file"), std::string::npos) << s.last_error;
  // Backoff 100 ms doubling to 2 s: attempts after 0.1, 0.3, 0.7, 1.5, 3.1 s (+ a cycle each).
  ASSERT_GE(attempts.size(), 4u);
  ASSERT_LE(attempts.size(), 7u);
  for (std::size_t i = 2; i < attempts.size(); ++i) {
    const Nanos gap = attempts[i] - attempts[i - 1], before = attempts[i - 1] - attempts[i - 2];
    EXPECT_GE(gap, std::min<Nanos>(2 * before - 40ms, 2s)) << "attempt " << i;
    EXPECT_LE(gap, 2s + 20ms);
  }
  // A board appears again at the same path: the driver reconnects and re-initialises.
  rig.plugIn();
  for (int i = 0; i < 150 && rig.driver().state() != DriverState::kRunning; ++i) rig.cycle();
  ASSERT_EQ(rig.driver().state(), DriverState::kRunning) << rig.driver().status().last_error;
  EXPECT_EQ(rig.driver().counters().reinits, 1u);
  rig.drive(Eigen::Vector3d(0.3, 0.3, 0.3), 1.0);
  expectTracking(rig.board(), Eigen::Vector3d(0.3, 0.3, 0.3), 0.02);
}

TEST(Tmc200DriverPty, AMissingPortIsReportedWithItsPath) {
  Driver driver(std::make_unique<SerialPort>("/dev/omni-no-such-tty"));
  driver.service(Nanos(0));
  EXPECT_EQ(driver.state(), DriverState::kDisconnected);
  EXPECT_NE(driver.status().last_error.find("/dev/omni-no-such-tty"), std::string::npos);
  SerialPort port("/dev/omni-no-such-tty");
  try {
    port.open();
    FAIL() << "opened a missing port";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("serial /dev/omni-no-such-tty: open"), std::string::npos) << e.what();
    EXPECT_EQ(e.code().value(), ENOENT);
  }
}

TEST(Tmc200DriverPty, ASilentBoardFailsAfterTenPings) {
  EmulatorConfig ec;
  ec.faults.drop_answer = 1.0;
  Rig rig({}, ec);
  // Each ping expires at the first cycle more than 200 ms after it: 220 ms. The tenth expires
  // at 2.2 s; the port is reopened 100 ms later.
  for (int i = 0; i < 113; ++i) rig.cycle();
  EXPECT_EQ(rig.driver().counters().init_failures, 1u);
  EXPECT_NE(rig.driver().status().last_error.find("10 SMODE pings"), std::string::npos)
      << rig.driver().status().last_error;
  int pings = 0;
  for (const auto& l : rig.board().receivedLines()) pings += l == "SMODE 2";
  EXPECT_EQ(pings, 10);
}

TEST(Tmc200DriverPty, TheWatchdogStopsTheMotorsWhenTheDriverFallsSilent) {
  Rig rig;
  ASSERT_TRUE(rig.runUntilRunning());
  const Eigen::Vector3d wheels(1.0, 1.0, 1.0);
  rig.drive(wheels, 1.0);
  expectTracking(rig.board(), wheels, 0.02);
  rig.advance(220ms);  // the last SV went out 20 ms before: 240 ms of SMZNM 25's 250 ms
  EXPECT_FALSE(rig.board().watchdogStopped());
  rig.advance(20ms);
  EXPECT_TRUE(rig.board().watchdogStopped());
  rig.advance(500ms);
  for (double w : rig.board().wheelSpeeds()) EXPECT_LT(std::abs(w), 0.02);
  rig.drive(wheels, 1.5);
  EXPECT_FALSE(rig.board().watchdogStopped());
  expectTracking(rig.board(), wheels, 0.02);
  EXPECT_EQ(rig.driver().counters().reinits, 0u);
}

TEST(Tmc200DriverPty, AKickReplacesOneSvAndEndsInALaterCycle) {
  DriverConfig cfg;
  cfg.status_poll_interval = Nanos(0);  // exact line sequences below
  Rig rig(cfg);
  ASSERT_TRUE(rig.runUntilRunning());
  const Eigen::Vector3d wheels(0.2, 0.2, 0.2);
  rig.drive(wheels, 0.5);
  EXPECT_TRUE(rig.driver().status().kicker_ready);
  std::size_t before = rig.board().counters().lines_received;
  const CycleResult kick = rig.cycle(wheels, 128);
  ASSERT_TRUE(kick.kick);
  EXPECT_FALSE(kick.setpoint_sent);
  EXPECT_EQ(kick.kick->duration, 32ms);
  EXPECT_EQ(linesSince(rig.board(), before), std::vector<std::string>{"SP1L 3"});
  EXPECT_FALSE(rig.driver().status().kicker_ready);
  before = rig.board().counters().lines_received;
  rig.cycle(wheels);  // 20 ms into the 32 ms pulse
  EXPECT_EQ(linesSince(rig.board(), before), std::vector<std::string>{"SV 107 107 107"});
  before = rig.board().counters().lines_received;
  rig.cycle(wheels);  // 40 ms: the pulse is over
  EXPECT_EQ(linesSince(rig.board(), before), (std::vector<std::string>{"SP1L 0", "SV 107 107 107"}));
  const auto events = rig.board().takeKickEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].duration, 40ms) << "PC timing: the pulse ends at the next cycle";
  EXPECT_TRUE(events[0].high_level);
}

TEST(Tmc200DriverPty, ServicingAtTheDeadlineTimesThePulseExactly) {
  DriverConfig cfg;
  cfg.status_poll_interval = Nanos(0);  // exact line sequences below
  Rig rig(cfg);
  ASSERT_TRUE(rig.runUntilRunning());
  rig.drive(Eigen::Vector3d::Zero(), 0.5);
  const Nanos start = rig.now();
  const CycleResult kick = rig.driver().cycle(start, Eigen::Vector3d::Zero(), 1);
  ASSERT_TRUE(kick.kick);
  EXPECT_EQ(kick.kick->duration, 500us);
  EXPECT_EQ(kick.kick->port_value, 1);
  ASSERT_TRUE(rig.quiesce());
  const auto deadline = rig.driver().nextDeadline();
  ASSERT_TRUE(deadline);
  EXPECT_EQ(*deadline, start + 500us);
  rig.host().advance(500us);
  rig.driver().service(*deadline);
  ASSERT_TRUE(rig.quiesce());
  const auto events = rig.board().takeKickEvents();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].duration, 500us);
  EXPECT_FALSE(events[0].high_level);
}

TEST(Tmc200DriverPty, KicksAreAtLeast400MsApart) {
  DriverConfig cfg;
  cfg.status_poll_interval = Nanos(0);  // exact line sequences below
  Rig rig(cfg);
  ASSERT_TRUE(rig.runUntilRunning());
  rig.drive(Eigen::Vector3d::Zero(), 0.5);
  int started = 0;
  for (int i = 0; i < 100; ++i) started += rig.cycle(Eigen::Vector3d::Zero(), 40).kick.has_value();
  const auto events = rig.board().takeKickEvents();
  ASSERT_EQ(events.size(), 5u);  // at 0, 0.4, 0.8, 1.2, 1.6 s of the 2 s
  EXPECT_EQ(started, 5);
  for (std::size_t i = 1; i < events.size(); ++i) EXPECT_GE(events[i].start - events[i - 1].start, 400ms);
  EXPECT_EQ(rig.driver().counters().kicks, 5u);
  EXPECT_EQ(rig.driver().counters().kicks_rejected, 95u);
}

TEST(Tmc200DriverPty, NanAndInfinityNeverReachTheWire) {
  DriverConfig cfg;
  cfg.status_poll_interval = Nanos(0);  // exact line sequences below
  Rig rig(cfg);
  ASSERT_TRUE(rig.runUntilRunning());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  rig.drive(Eigen::Vector3d(0.5, 0.5, 0.5), 0.2);
  for (const Eigen::Vector3d& bad : {Eigen::Vector3d(nan, 0.5, 0.5), Eigen::Vector3d(0.5, inf, 0.5),
                                     Eigen::Vector3d(0.5, 0.5, -inf)}) {
    const std::size_t before = rig.board().counters().lines_received;
    rig.cycle(bad);
    EXPECT_EQ(linesSince(rig.board(), before), std::vector<std::string>{"SV 0 0 0"});
  }
  rig.cycle(Eigen::Vector3d(9.0, -9.0, 0.0));
  EXPECT_EQ(rig.board().receivedLines().back(), "SV 1024 -1024 0");
  for (const auto& l : rig.board().receivedLines()) {
    EXPECT_EQ(l.find("nan"), std::string::npos) << l;
    EXPECT_EQ(l.find("inf"), std::string::npos) << l;
  }
  EXPECT_EQ(rig.driver().counters().nonfinite_setpoints, 3u);
  EXPECT_EQ(rig.driver().counters().clipped_setpoints, 1u);
}

TEST(Tmc200DriverPty, CloseStopsTheMotors) {
  Rig rig;
  ASSERT_TRUE(rig.runUntilRunning());
  rig.drive(Eigen::Vector3d(0.5, 0.5, 0.5), 0.2);
  rig.driver().close();
  EXPECT_EQ(rig.driver().state(), DriverState::kDisconnected);
  for (int i = 0; i < 100 && rig.host().counters().bytes_read < rig.driver().counters().bytes_sent; ++i) {
    rig.host().service(500ms);
  }
  EXPECT_EQ(rig.board().receivedLines().back(), "SV 0 0 0");
}

TEST(Tmc200DriverPty, RandomLineFaultsNeverStopTheRobotForLong) {
  EmulatorConfig ec;
  ec.faults.seed = 42;
  ec.faults.drop_answer = 0.03;
  ec.faults.garble_byte = 0.03;
  ec.faults.delay = 0.03;
  Rig rig({}, ec);
  ASSERT_TRUE(rig.runUntilRunning());
  const Eigen::Vector3d wheels(0.6, -0.3, 0.1);
  int running = 0;
  for (int i = 0; i < 500; ++i) running += rig.cycle(wheels).state == DriverState::kRunning;
  EXPECT_GT(running, 450);
  EXPECT_EQ(rig.driver().state(), DriverState::kRunning);
  EXPECT_GT(rig.board().counters().answers_garbled, 0u);
  EXPECT_GT(rig.board().counters().answers_dropped, 0u);
  EXPECT_GT(rig.driver().counters().garbled_lines + rig.driver().counters().unanswered, 0u);
  rig.drive(wheels, 0.5);
  expectTracking(rig.board(), wheels, 0.03);
}

}  // namespace
}  // namespace omni::hw::tmc200

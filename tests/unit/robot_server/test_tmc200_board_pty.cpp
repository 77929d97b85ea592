// The real board adapter (Tmc200Board over hw::tmc200::Driver) against the real emulator on a
// pseudo-terminal, paced as in lockstep: the test plays field_sim — a thread moves the pty's
// bytes, and the emulated board's time advances one 20 ms tick after each cycle's answer. Each
// drive command runs one cycle at its stamp, waits for the board's answer and publishes the
// odometry of that answer at once.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "core/kinematics/three_wheel.hpp"
#include "robot_server/robot_server.hpp"
#include "robot_server/tmc200_board.hpp"
#include "tmc200/emulator_host.hpp"

namespace omni::robot_server {
namespace {

using namespace std::chrono_literals;
constexpr std::int64_t kTick = 20'000'000;

/// The emulated board on a pty, serviced by its own thread like field_sim's loop.
class EmulatedBoard {
 public:
  EmulatedBoard() : thread_([this] { loop(); }) {}
  ~EmulatedBoard() {
    running_ = false;
    thread_.join();
  }
  const std::string& path() const { return host_.path(); }

  /// The board's time moves on by dt (the simulator's step after a tick).
  void advance(std::chrono::nanoseconds dt) {
    std::lock_guard lock(mutex_);
    host_.advance(dt);
  }
  std::array<double, 3> wheelSpeeds() {
    std::lock_guard lock(mutex_);
    return host_.emulator().wheelSpeeds();
  }
  std::uint64_t setpoints() {
    std::lock_guard lock(mutex_);
    return host_.emulator().counters().setpoints;
  }

 private:
  void loop() {
    while (running_) {
      {
        std::lock_guard lock(mutex_);
        host_.service(0ms);
      }
      std::this_thread::sleep_for(100us);
    }
  }

  std::mutex mutex_;
  hw::tmc200::EmulatorHost host_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

TEST(Tmc200BoardPty, DriveCommandsTurnTheEmulatedWheelsAndOdometryComesBackInTheSameCycle) {
  EmulatedBoard emulated;
  hw::tmc200::DriverConfig driver_config;  // field player base, the driver's defaults
  // A generous wall bound: the answer normally comes within a millisecond.
  Tmc200Board board(emulated.path(), 57600, driver_config, 2000ms);
  frame::HealthStats health("robot_server");
  RobotServerConfig config;
  config.robot = 1;
  config.lockstep = true;
  RobotServer server(config, board, health);

  const Eigen::Vector3d v(0.6, 0.3, 1.0);
  const Eigen::Vector3d wheels = core::inverseKinematicsRobot(config.geometry, v);
  std::optional<msg::Odometry> last;
  int odometry_count = 0;
  for (int k = 0; k < 75; ++k) {  // 1.5 s of simulated time
    msg::DriveCommand cmd;
    cmd.robot(1);
    cmd.seq(static_cast<std::uint32_t>(k));
    cmd.stamp_ns(k * kTick);
    cmd.vx(v.x());
    cmd.vy(v.y());
    cmd.omega(v.z());
    const RobotServerOutput out = server.onDriveCommand(cmd, 0);
    ASSERT_TRUE(out.accepted);
    if (k == 0) {
      // The whole initialisation ran inside the first cycle's wait; then its SV went out.
      EXPECT_EQ(board.driver().state(), hw::tmc200::DriverState::kRunning);
    }
    ASSERT_TRUE(out.odometry.has_value()) << "cycle " << k;
    EXPECT_EQ(out.odometry->stamp_ns(), k * kTick) << "stamped with the command's time";
    if (k > 0) {
      EXPECT_EQ(out.odometry->interval_ns(), kTick);
    }
    last = out.odometry;
    ++odometry_count;
    emulated.advance(20ms);
  }
  EXPECT_EQ(odometry_count, 75);
  EXPECT_EQ(emulated.setpoints(), 75u) << "one SV per cycle";
  const std::array<double, 3> turning = emulated.wheelSpeeds();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(turning[static_cast<std::size_t>(i)], wheels(i), 0.03) << "emulated wheel " << i + 1;
    EXPECT_NEAR(last->wheel_speeds()[static_cast<std::size_t>(i)], wheels(i), 0.03) << "odometry wheel " << i + 1;
  }
  // At steady speed one interval's increment is v over 20 ms.
  EXPECT_NEAR(last->increment().x(), v.x() * 0.02, 0.002);
  EXPECT_NEAR(last->increment().theta(), v.z() * 0.02, 0.002);
  EXPECT_EQ(health.snapshot(0).counter(kAnswerWaitsExpired), 0u);

  // Tactics stops: the ticks after the timeout send SV 0 0 0 and the wheels stop.
  for (int k = 75; k < 125; ++k) {
    msg::SimTick t;
    t.tick(static_cast<std::uint64_t>(k));
    t.sim_time_ns(k * kTick);
    server.onTick(t);
    emulated.advance(20ms);
  }
  for (double w : emulated.wheelSpeeds()) EXPECT_NEAR(w, 0.0, 0.03);
  EXPECT_EQ(health.snapshot(0).counter(kDriveTimeouts), 1u);
}

}  // namespace
}  // namespace omni::robot_server

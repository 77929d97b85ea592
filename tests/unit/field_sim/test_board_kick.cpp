// A kick's strength through the whole serial path in lockstep: robot_server's board adapter
// (Tmc200Board over the driver) fires the kicker on field_sim's emulated board (BoardBridge on
// a pty), paced as field_sim paces it — beginTick, wait for the answer, command, finishTick.
// The pulse's length (0.5–32 ms) is all the board learns of the strength; the bridge must
// decode the strength that was asked for, not the tick's length.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "core/kinematics/three_wheel.hpp"
#include "field_sim/board_bridge.hpp"
#include "robot_server/tmc200_board.hpp"

namespace omni::field_sim {
namespace {

using namespace std::chrono_literals;
constexpr std::int64_t kTickNs = 20'000'000;

/// field_sim's side: the bridge serviced by its own thread, ticks driven by the test.
class SimSide {
 public:
  SimSide() : bridge_(RobotKey{0, 1}, core::RobotGeometry::fieldPlayer()), thread_([this] { loop(); }) {}
  ~SimSide() {
    running_ = false;
    thread_.join();
  }
  std::string port() {
    std::lock_guard lock(mutex_);
    return bridge_.port();
  }
  void begin(std::uint64_t tick) {
    std::lock_guard lock(mutex_);
    bridge_.beginTick(tick);
  }
  /// Waits (bounded) for the tick's answer, then steps it; the tick's command.
  RobotCommand finish(std::uint64_t tick) {
    const auto until = std::chrono::steady_clock::now() + 2s;
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        if (bridge_.answered() || std::chrono::steady_clock::now() > until) {
          const RobotCommand c = bridge_.command(tick);
          bridge_.finishTick(Eigen::Vector3d::Zero(), std::chrono::nanoseconds(kTickNs));
          return c;
        }
      }
      std::this_thread::sleep_for(100us);
    }
  }

 private:
  void loop() {
    while (running_) {
      {
        std::lock_guard lock(mutex_);
        bridge_.service(0ms);
      }
      std::this_thread::sleep_for(50us);
    }
  }

  std::mutex mutex_;
  BoardBridge bridge_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

TEST(BoardKick, TheAskedStrengthReachesTheSimulatedBallThroughThePty) {
  SimSide sim;
  robot_server::Tmc200Board board(sim.port(), 57600, hw::tmc200::DriverConfig{}, 2000ms);
  std::uint64_t tick = 0;
  auto cycle = [&](int kick) {
    sim.begin(tick);
    board.cycle(static_cast<std::int64_t>(tick) * kTickNs, Eigen::Vector3d::Zero(), kick);
    const RobotCommand c = sim.finish(tick);
    ++tick;
    return c;
  };
  for (int k = 0; k < 5; ++k) EXPECT_EQ(cycle(0).kick_strength, 0);  // init, then SV cycles
  // Weakest, a low-level one, the longest low-level pulse's neighbour, a long one, the strongest:
  // pulses from 0.5 ms to 32 ms, shorter and longer than a tick.
  // Measured here: decoded within ±2 of the asked strength. The pulse passes the pty in real
  // time, so a loaded machine's scheduling delay lengthens it; ±8 strengths is about 2 ms. A
  // pulse cut at the tick (the fault this guards against) decodes 17, 64, 100 and 128 alike.
  int previous = 0;
  for (const int strength : {1, 17, 64, 100, 128}) {
    const RobotCommand kicked = cycle(strength);
    EXPECT_LE(std::abs(kicked.kick_strength - strength), 8) << "asked " << strength;
    EXPECT_GT(kicked.kick_strength, previous) << "asked " << strength;
    previous = kicked.kick_strength;
    for (int k = 0; k < 25; ++k) EXPECT_EQ(cycle(0).kick_strength, 0);  // 500 ms: kick spacing
  }
}

}  // namespace
}  // namespace omni::field_sim

#pragma once
// Tmc200Board: the MotorBoard of the robot server over hw::tmc200::Driver on a serial port
// (a real /dev/ttyUSB*, or the pty of an emulated board in simulation).
//
// The driver never blocks and takes the caller's time. This adapter passes it the service's
// time (simulated time in lockstep, the steady realtime clock otherwise) and adds one thing
// the driver leaves to its caller: with answer_wait > 0, cycle() waits (wall clock, at most
// answer_wait) until every command it sent has been answered, feeding the answers to the
// driver as they come. That is how lockstep works (services/README.md): the simulated board
// answers an SV at once at the tick's simulated time, and the odometry of that answer is
// published within the same cycle, stamped with the cycle's time. The same wait also runs a
// whole (re)initialisation within one cycle (each init command is sent after the previous
// answer); when the board became ready during the wait, the cycle's set points go out at once
// (a second driver cycle at the same time) and their answer is awaited too. The wait is the
// only wall-clock dependence besides the realtime loop itself, with one more in a kick cycle:
// the kick pulse (0.5–32 ms) is timed in real time within the cycle — the adapter sleeps the
// pulse's duration and services the driver at the pulse's end, so SP1L 0 follows SP1L <fire>
// after the pulse's length on the line, where the emulated board measures it (the strength
// reaches the simulated ball; field_sim's BoardBridge waits for the whole pulse); the driver's own timeouts run
// on the time it is given. With answer_wait = 0 (realtime) cycle() never blocks and the caller
// reads answers with waitReadable()/service() between cycles.
//
// Feedback is reported once per line: after each driver call the adapter looks at the driver's
// feedback counter and its latest feedback. When several lines arrived in one read (only after
// an answer came later than the wait), only the latest is visible; the motion of the interval
// they cover is then that line's velocity over the interval (as the driver integrates a gap).

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "robot_server/motor_board.hpp"
#include "tmc200/driver.hpp"

namespace omni::robot_server {

class Tmc200Board final : public MotorBoard {
 public:
  /// Opens `port` (57,600 baud unless told otherwise) on the first call. Throws
  /// std::invalid_argument for an empty path, a bad baud rate or an invalid driver config.
  Tmc200Board(const std::string& port, int baud, hw::tmc200::DriverConfig config,
              std::chrono::milliseconds answer_wait);
  ~Tmc200Board() override;
  Tmc200Board(const Tmc200Board&) = delete;
  Tmc200Board& operator=(const Tmc200Board&) = delete;

  BoardReport cycle(std::int64_t now_ns, const Eigen::Vector3d& wheel_speeds,
                    int kick_strength) override;
  BoardReport service(std::int64_t now_ns) override;
  BoardHealth health() const override;

  /// Waits up to `timeout` for the board's answers; false at once when the port is closed.
  bool waitReadable(std::chrono::milliseconds timeout) { return driver_.waitReadable(timeout); }
  bool portOpen() const { return driver_.status().port_open; }
  /// Stops the motors (SV 0 0 0) and closes the port; the next call reopens it.
  void close() { driver_.close(); }

  const hw::tmc200::Driver& driver() const { return driver_; }

 private:
  void harvest();
  /// Waits for the answers to every pending command (bounded by answer_wait_); false when the
  /// wait ran out with commands still pending.
  bool awaitAnswers(hw::tmc200::Nanos now);
  /// Lockstep kick cycle: lets `pulse` run its length in real time, ends it and awaits the
  /// answer; false when that answer did not come within answer_wait.
  bool runPulse(hw::tmc200::Nanos now, const hw::tmc200::KickPulse& pulse);
  BoardReport report();

  hw::tmc200::Driver driver_;
  std::chrono::milliseconds answer_wait_;
  std::uint64_t seen_lines_ = 0;
  std::optional<hw::tmc200::Nanos> seen_measured_at_;
  std::optional<BoardFeedback> feedback_;  ///< harvested, not reported yet
};

}  // namespace omni::robot_server

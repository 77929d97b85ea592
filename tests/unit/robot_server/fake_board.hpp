#pragma once
// A MotorBoard that records what the robot server asks of it and answers with scripted
// feedback and health.

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "robot_server/motor_board.hpp"

namespace omni::robot_server::testing {

struct RecordedCycle {
  std::int64_t now_ns = 0;
  Eigen::Vector3d wheels = Eigen::Vector3d::Zero();
  int kick = 0;
};

class FakeBoard final : public MotorBoard {
 public:
  FakeBoard() { board_health.running = true; }

  BoardReport cycle(std::int64_t now_ns, const Eigen::Vector3d& wheel_speeds,
                    int kick_strength) override {
    cycles.push_back({now_ns, wheel_speeds, kick_strength});
    BoardReport r = next();
    r.command_sent = true;
    r.kick_started = kick_strength > 0;
    return r;
  }
  BoardReport service(std::int64_t now_ns) override {
    services.push_back(now_ns);
    return next();
  }
  BoardHealth health() const override { return board_health; }

  /// The next report (cycle or service) carries this feedback.
  void queueFeedback(const BoardFeedback& f) { feedback.push_back(f); }

  std::vector<RecordedCycle> cycles;
  std::vector<std::int64_t> services;
  std::deque<BoardFeedback> feedback;
  BoardHealth board_health;

 private:
  BoardReport next() {
    BoardReport r;
    r.running = board_health.running;
    if (!feedback.empty()) {
      r.feedback = feedback.front();
      feedback.pop_front();
    }
    return r;
  }
};

}  // namespace omni::robot_server::testing

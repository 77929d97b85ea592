#pragma once
// A synthetic field for the arbiter tests: robots and a ball the test moves by hand, one
// SimTruth per 20 ms tick, the arbiter's ball placements applied to the next tick (as field_sim
// does), and every call and report collected.

#include <cstdint>
#include <string>
#include <vector>

#include "arbiter/arbiter.hpp"

namespace omni::arbiter::test {

constexpr std::int64_t kTickNs = 20'000'000;

struct Bot {
  std::uint8_t team = 0;
  std::uint8_t id = 1;
  double x = 0.0;
  double y = 0.0;
  double vx = 0.0;  // robot frame, as in RobotTruth
  double vy = 0.0;
  bool holds = false;
};

inline msg::SimEvent event(msg::SimEventKind kind, double x, double y, std::uint8_t team, std::uint8_t robot = 1,
                           std::int8_t goal_side = 0) {
  msg::SimEvent e;
  e.kind(kind);
  e.position().x(x);
  e.position().y(y);
  e.team(team);
  e.robot(robot);
  e.goal_side(goal_side);
  return e;
}

/// Robots far from the centre spot and from each other, standing still: two per team.
inline std::vector<Bot> standardBots() {
  return {{0, 1, -8.0, 0.0}, {0, 2, -4.0, 2.0}, {1, 1, 8.0, 0.0}, {1, 2, 4.0, -2.0}};
}

class Field {
 public:
  explicit Field(ArbiterConfig config = {}) : arbiter(config) {}

  Arbiter arbiter;
  std::vector<Bot> bots = standardBots();
  double ball_x = 0.0, ball_y = 0.0, ball_vx = 0.0, ball_vy = 0.0;
  std::int64_t t_ns = 0;
  std::vector<msg::ArbiterCall> calls;
  std::vector<msg::SimControl> placements;
  std::vector<msg::MatchReport> reports;

  double seconds() const { return static_cast<double>(t_ns) * 1e-9; }

  msg::SimTruth truth(const std::vector<msg::SimEvent>& events = {}) const {
    msg::SimTruth m;
    m.tick(static_cast<std::uint64_t>(t_ns / kTickNs));
    m.sim_time_ns(t_ns);
    for (const Bot& b : bots) {
      msg::RobotTruth r;
      r.team(b.team);
      r.robot(b.id);
      r.pose().x(b.x);
      r.pose().y(b.y);
      r.velocity().vx(b.vx);
      r.velocity().vy(b.vy);
      r.holds_ball(b.holds);
      m.robots().push_back(r);
    }
    m.ball_position().x(ball_x);
    m.ball_position().y(ball_y);
    m.ball_velocity().x(ball_vx);
    m.ball_velocity().y(ball_vy);
    for (const msg::SimEvent& e : events) m.events().push_back(e);
    return m;
  }

  /// Feeds one prepared sample as it is (no time advance, nothing applied).
  Arbiter::Output feed(const msg::SimTruth& m) {
    Arbiter::Output out = arbiter.step(m);
    collect(out);
    return out;
  }

  /// One tick: the sample at the current time, then time advances by a tick.
  Arbiter::Output tick(const std::vector<msg::SimEvent>& events = {}) {
    Arbiter::Output out = feed(truth(events));
    t_ns += kTickNs;
    return out;
  }

  /// Ticks for `s` seconds.
  void run(double s) {
    const std::int64_t until = t_ns + static_cast<std::int64_t>(s * 1e9 + 0.5);
    while (t_ns < until) tick();
  }

  /// Ticks until `command` was called (at most `max_s`); true if it was.
  bool runUntil(msg::RefereeCommand command, double max_s = 60.0) {
    const std::size_t from = calls.size();
    const std::int64_t until = t_ns + static_cast<std::int64_t>(max_s * 1e9);
    while (t_ns < until) {
      tick();
      for (std::size_t i = from; i < calls.size(); ++i) {
        if (calls[i].command() == command) return true;
      }
    }
    return false;
  }

  /// The commands called from index `from` on.
  std::vector<msg::RefereeCommand> commands(std::size_t from = 0) const {
    std::vector<msg::RefereeCommand> c;
    for (std::size_t i = from; i < calls.size(); ++i) c.push_back(calls[i].command());
    return c;
  }

  std::uint32_t violations(const std::string& kind, int team) const {
    const msg::MatchReport report = arbiter.report();
    for (const msg::ViolationCount& v : report.violations()) {
      if (v.kind() == kind && v.team() == team) return v.count();
    }
    return 0xFFFFFFFFu;
  }

 private:
  void collect(const Arbiter::Output& out) {
    for (const msg::SimControl& c : out.placements) {
      placements.push_back(c);
      ball_x = c.position().x();
      ball_y = c.position().y();
      ball_vx = c.velocity().x();
      ball_vy = c.velocity().y();
    }
    calls.insert(calls.end(), out.calls.begin(), out.calls.end());
    if (out.report) reports.push_back(*out.report);
  }
};

/// A field whose first kick-off was started: in play, robots standing still.
inline void startPlaying(Field& f) { f.runUntil(msg::COMMAND_START); }

}  // namespace omni::arbiter::test

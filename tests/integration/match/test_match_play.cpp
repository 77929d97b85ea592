// Matches as real processes, checked in the simulator's ground truth (sim/truth), with time
// bounds in simulated time only. In (a), (b) and (e) the test is the referee: it writes
// arbiter/call on the field domain, and omni-refbox --auto sends each call to both bridges over
// TCP, which publish referee/state to their teams; (c) runs omni-match with the real arbiter.
//   (a) STOP reaches every robot of both teams, and each stands still within 1 s of it;
//   (b) kick-off for team 0: its robots take kick-off positions, team 1 keeps 3 m from the ball;
//   (c) a 1 v 0 match scores within 3 simulated minutes, and within 1 minute in realtime;
//   (e) a robot stack started late learns the current game state (a kick-off being prepared)
//       at once and plays it.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "dds/domains.hpp"
#include "dds/typed.hpp"
#include "match_launcher.hpp"
#include "match_plan.hpp"
#include "msg/matchPubSubTypes.h"
#include "msg/refereePubSubTypes.h"
#include "msg/simPubSubTypes.h"
#include "process/child_process.hpp"
#include "robot_probe.hpp"
#include "support/domain_slot.hpp"

namespace omni {
namespace {

using namespace std::chrono_literals;
using TruthReader = dds::Reader<msg::SimTruth, msg::SimTruthPubSubType>;
using StateReader = dds::Reader<msg::RefereeState, msg::RefereeStatePubSubType>;
using CallWriter = dds::Writer<msg::ArbiterCall, msg::ArbiterCallPubSubType>;
constexpr std::uint8_t kNoTeam = 255;

double simSeconds(const msg::SimTruth& t) { return static_cast<double>(t.sim_time_ns()) * 1e-9; }
double speed(const msg::RobotTruth& r) { return std::hypot(r.velocity().vx(), r.velocity().vy()); }
double ballDistance(const msg::SimTruth& t, const msg::RobotTruth& r) {
  return std::hypot(r.pose().x() - t.ball_position().x(), r.pose().y() - t.ball_position().y());
}
std::string name(const msg::RobotTruth& r) {
  return "team " + std::to_string(r.team()) + " robot " + std::to_string(r.robot());
}

tools::MatchSetup testSetup(int offset, const std::string& test, const std::string& size) {
  tools::MatchSetup s;
  s.launch = tools::matchLaunchOptions({tools::parseMatchSize(size), 1, false, {}, {}});
  s.launch.bin_dir = OMNI_BIN_DIR;
  s.launch.domain_offset = offset;
  s.launch.log_dir = std::string(OMNI_TEST_LOG_DIR) + "/match_" + test;
  s.refbox_port = tools::refboxPortFor(offset);
  // OMNI_TEST_LOG_LEVEL=info makes every process of the test talk (logs in test-logs/match_*).
  if (const char* level = std::getenv("OMNI_TEST_LOG_LEVEL")) s.launch.log_level = level;
  return s;
}

// The test as the referee: arbiter/call, seq +1 per call.
class Referee {
 public:
  explicit Referee(dds::Participant& field) : writer_(field, dds::TopicId::ArbiterCall) {}
  void call(msg::RefereeCommand command, std::uint8_t team, double sim_s) {
    msg::ArbiterCall c;
    c.seq(++seq_);
    c.sim_time_ns(static_cast<std::int64_t>(sim_s * 1e9));
    c.command(command);
    c.target_team(team);
    c.robot(0);
    writer_.write(c);
  }

 private:
  CallWriter writer_;
  std::uint32_t seq_ = 0;
};

// Takes ground truth until `each` returns false, `until_sim` simulated seconds, a wall limit
// (a stalled simulation), or a process of the match ending (the match cannot go on as meant);
// returns the last simulated time seen.
double follow(TruthReader& truth, double until_sim, std::chrono::seconds wall_limit,
              tools::MatchLauncher& match, const std::function<bool(const msg::SimTruth&)>& each) {
  const auto deadline = std::chrono::steady_clock::now() + wall_limit;
  double t = 0.0;
  while (t < until_sim && std::chrono::steady_clock::now() < deadline) {
    if (!match.exited().empty()) return t;
    if (!truth.waitForData(200ms)) continue;
    for (const msg::SimTruth& s : truth.takeAll()) {
      if (s.robots().empty() || s.tick() == 0) continue;
      t = simSeconds(s);
      if (!each(s)) return t;
    }
  }
  return t;
}

std::string exitedList(tools::MatchLauncher& m) {
  std::string out;
  for (const auto& n : m.exited()) out += n + " ";
  return out.empty() ? "none" : out;
}

// Every robot's referee/state in its own robot domain, and when (in simulated time) a state
// with `command` first arrived there.
class RobotStates {
 public:
  RobotStates(const tools::LaunchOptions& launch) {
    for (const tools::SimRobot& r : launch.robots) {
      auto& e = entries_[{r.team, r.robot}];
      e.participant = std::make_unique<dds::Participant>(dds::robotDomain(r.team, r.robot, launch.domain_offset));
      e.reader = std::make_unique<StateReader>(*e.participant, dds::TopicId::RefereeState);
    }
  }
  /// Polls every reader; a state whose last_command is `command` marks its robot at `sim_s`.
  void poll(msg::RefereeCommand command, double sim_s) {
    for (auto& [key, e] : entries_) {
      for (const msg::RefereeState& s : e.reader->takeAll()) {
        e.latest = s;
        if (s.connected() && s.last_command() == command && !e.arrived) e.arrived = sim_s;
      }
    }
  }
  std::optional<double> arrival(int team, int robot) const { return entries_.at({team, robot}).arrived; }
  bool allArrived() const {
    for (const auto& [key, e] : entries_) {
      if (!e.arrived) return false;
    }
    return true;
  }
  void reset() {
    for (auto& [key, e] : entries_) e.arrived.reset();
  }

 private:
  struct Entry {
    std::unique_ptr<dds::Participant> participant;
    std::unique_ptr<StateReader> reader;
    std::optional<msg::RefereeState> latest;
    std::optional<double> arrived;
  };
  std::map<std::pair<int, int>, Entry> entries_;
};

// Field_sim, omni-refbox --auto, both bridges; no arbiter (the test is the referee).
void startRefereedField(tools::MatchLauncher& m) {
  m.startFieldSim();
  m.startRefbox();
  m.startBridge(0, 120s);
  m.startBridge(1, 120s);
}

TEST(MatchPlay, StopReachesEveryRobotOfBothTeamsAndAllStandStillWithin1s) {
  test::DomainSlot slot;
  tools::MatchSetup setup = testSetup(slot.offset(), "stop", "3v3");
  dds::Participant field(dds::fieldDomain(slot.offset()));
  TruthReader truth(field, dds::TopicId::SimTruth);
  Referee referee(field);
  RobotStates states(setup.launch);
  tools::MatchLauncher match(setup);
  startRefereedField(match);
  match.startRobots();

  // Kick-off for team 0, then play: the robots go for the ball.
  bool kicked_off = false, started = false;
  double start_sim = 0.0, fastest = 0.0;
  double t = follow(truth, 1e9, 300s, match, [&](const msg::SimTruth& s) {
    const double now = simSeconds(s);
    if (!kicked_off && now > 1.0) {
      referee.call(msg::COMMAND_KICKOFF, 0, now);
      kicked_off = true;
    }
    if (kicked_off && !started && now > 6.0) {
      referee.call(msg::COMMAND_START, kNoTeam, now);
      started = true;
      start_sim = now;
    }
    if (started) {
      for (const auto& r : s.robots()) fastest = std::max(fastest, speed(r));
    }
    states.poll(msg::COMMAND_START, now);  // consumes the states before the STOP
    return !(started && now > start_sim + 5.0);
  });
  ASSERT_TRUE(started) << "the simulation stalled at " << t << " s; exited: " << exitedList(match);
  EXPECT_GT(fastest, 0.3) << "nobody moved after START: the STOP below would prove nothing";

  states.reset();
  referee.call(msg::COMMAND_STOP, kNoTeam, t);
  // Per robot: the simulated time its robot domain got STOP, and from 1 s after that, its
  // largest speed.
  std::map<std::pair<int, int>, double> moving_after;
  std::optional<double> all_arrived;
  t = follow(truth, 1e9, 300s, match, [&](const msg::SimTruth& s) {
    const double now = simSeconds(s);
    states.poll(msg::COMMAND_STOP, now);
    for (const auto& r : s.robots()) {
      const auto arrived = states.arrival(r.team(), r.robot());
      if (!arrived || now < *arrived + 1.0) continue;
      double& m = moving_after[{r.team(), r.robot()}];
      m = std::max({m, speed(r), 0.3 * std::abs(r.velocity().omega())});
    }
    if (!all_arrived && states.allArrived()) all_arrived = now;
    return !(all_arrived && now > *all_arrived + 3.0);
  });
  ASSERT_TRUE(all_arrived.has_value()) << "STOP did not reach every robot by " << t << " s";
  ASSERT_EQ(moving_after.size(), setup.launch.robots.size());
  for (const auto& [key, m] : moving_after) {
    // Standing still: below 5 cm/s (and 0.17 rad/s), from 1 s after the robot got STOP.
    EXPECT_LT(m, 0.05) << "team " << key.first << " robot " << key.second << " still moves";
  }
  EXPECT_EQ(exitedList(match), "none");
}

TEST(MatchPlay, KickOffForTeam0PositionsItsRobotsAndKeepsTeam1ThreeMetresAway) {
  test::DomainSlot slot;
  tools::MatchSetup setup = testSetup(slot.offset(), "kickoff", "3v3");
  dds::Participant field(dds::fieldDomain(slot.offset()));
  TruthReader truth(field, dds::TopicId::SimTruth);
  Referee referee(field);
  std::map<std::string, std::unique_ptr<test::RobotProbe>> probes;  // by name(), for failures
  for (const tools::SimRobot& r : setup.launch.robots) {
    probes["team " + std::to_string(r.team) + " robot " + std::to_string(r.robot)] =
        std::make_unique<test::RobotProbe>(r.team, r.robot, slot.offset());
  }
  tools::MatchLauncher match(setup);
  startRefereedField(match);
  match.startRobots();

  // Team 1's field players start 2.9 m from the ball: they have to move away.
  bool called = false;
  double called_at = 0.0;
  std::optional<msg::SimTruth> last;
  std::map<std::string, double> team1_closest;  // over the last 3 s
  std::map<std::string, std::string> team1_where;  // where and when it was closest
  std::optional<std::string> ball_moved;  // when the ball first left the spot, and who was nearest
  std::string nearest_to_ball;
  const double t = follow(truth, 1e9, 300s, match, [&](const msg::SimTruth& s) {
    const double now = simSeconds(s);
    if (!called && now > 1.0) {
      referee.call(msg::COMMAND_KICKOFF, 0, now);
      called = true;
      called_at = now;
    }
    if (called && now > called_at + 9.0) {
      for (const auto& r : s.robots()) {
        if (r.team() != 1) continue;
        auto [it, fresh] = team1_closest.emplace(name(r), ballDistance(s, r));
        if (fresh || ballDistance(s, r) <= it->second) {
          it->second = ballDistance(s, r);
          std::ostringstream where;
          where << "at (" << r.pose().x() << ", " << r.pose().y() << ") at " << now << " s, ball at ("
                << s.ball_position().x() << ", " << s.ball_position().y() << ")";
          team1_where[name(r)] = where.str();
        }
      }
    }
    for (auto& [n, p] : probes) p->poll();
    if (!ball_moved && std::hypot(s.ball_position().x(), s.ball_position().y()) > 0.1) {
      const msg::RobotTruth* nearest = nullptr;
      for (const auto& r : s.robots()) {
        if (!nearest || ballDistance(s, r) < ballDistance(s, *nearest)) nearest = &r;
      }
      std::ostringstream what;
      what << "the ball left the spot at " << now << " s (called at " << called_at << " s), ball at ("
           << s.ball_position().x() << ", " << s.ball_position().y() << ")";
      if (nearest) {
        nearest_to_ball = name(*nearest);
        what << ", nearest " << nearest_to_ball << " at (" << nearest->pose().x() << ", "
             << nearest->pose().y() << ", " << nearest->pose().theta() << ")";
      }
      ball_moved = what.str();
    }
    last = s;
    return now < called_at + 12.0;
  });
  ASSERT_TRUE(called && t >= called_at + 12.0) << "stalled at " << t << " s; exited: " << exitedList(match);
  ASSERT_TRUE(last.has_value());
  // The ball waits on the centre spot: not in play before START (a ball that moved 0.5 m is in
  // play, as tactics counts a restart taken).
  EXPECT_LT(std::hypot(last->ball_position().x(), last->ball_position().y()), 0.5)
      << "the ball was played before START: " << ball_moved.value_or("?") << "\n"
      << (probes.count(nearest_to_ball) ? probes.at(nearest_to_ball)->describe() : "");
  double kicker = 1e9;
  std::ostringstream team0;
  for (const auto& r : last->robots()) {
    if (r.team() == 0) {
      team0 << ' ' << name(r) << " at (" << r.pose().x() << ", " << r.pose().y() << ")";
      EXPECT_LT(r.pose().x(), 0.15) << name(r) << " left its half";
      kicker = std::min(kicker, ballDistance(*last, r));
    } else {
      EXPECT_GT(r.pose().x(), -0.15) << name(r) << " left its half";
    }
  }
  EXPECT_LT(kicker, 1.0) << "no robot of team 0 stands at the ball to take the kick-off:" << team0.str()
                         << "\n" << probes.at("team 0 robot 2")->describe() << "\n"
                         << probes.at("team 0 robot 3")->describe();
  ASSERT_EQ(team1_closest.size(), 3u);
  for (const auto& [robot, closest] : team1_closest) {
    EXPECT_GE(closest, 3.0) << robot << " came within " << closest << " m of the ball, "
                            << team1_where[robot] << "\n" << probes.at(robot)->describe();
  }
  EXPECT_EQ(exitedList(match), "none");
}

// Runs omni-match itself (the real arbiter) with `args` on a domain slot of its own; checks its
// exit and its one result line, which it returns.
nlohmann::json runOmniMatch(const std::string& name, const std::string& args) {
  test::DomainSlot slot;
  const std::string log_dir = std::string(OMNI_TEST_LOG_DIR) + "/match_" + name;
  std::filesystem::create_directories(log_dir);
  const std::string out_file = log_dir + "/result.json";
  process::ChildProcess tool(
      "/bin/sh",
      {"-c", "exec " + std::string(OMNI_BIN_DIR) + "/omni-match " + args +
                 " --json --progress 10 --domain-locked --offset " + std::to_string(slot.offset()) +
                 " --log-dir " + log_dir + " > " + out_file},
      {}, log_dir + "/omni-match.err");
  const auto status = tool.wait(std::chrono::minutes(12));
  EXPECT_TRUE(status.has_value()) << "omni-match did not end";
  EXPECT_TRUE(process::exitedWith(status, 0)) << process::describeStatus(status);
  std::ifstream in(out_file);
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << "no result line";
    return nlohmann::json::object();
  }
  const auto r = nlohmann::json::parse(line);
  std::string extra;
  EXPECT_FALSE(std::getline(in, extra)) << "more than one line on stdout: " << extra;
  EXPECT_FALSE(r.contains("error")) << r.dump();
  EXPECT_TRUE(r.value("finished", false)) << r.dump();
  EXPECT_TRUE(r["stop"].value("clean", false)) << r.dump();
  return r;
}

TEST(MatchPlay, OneVersusZeroScoresWithinThreeSimulatedMinutes) {
  // Two halves of 1.5 simulated minutes.
  const auto r = runOmniMatch("1v0", "--size 1v0 --minutes 3 --seed 1");
  ASSERT_TRUE(r.contains("score")) << r.dump();
  EXPECT_GE(r["score"]["team0"].get<int>(), 1) << r.dump();
  EXPECT_LE(r["sim_seconds"].get<double>(), 3 * 60.0 + 60.0) << r.dump();
  EXPECT_GT(r["sim_speed"].get<double>(), 0.0);
}

// In realtime every process keeps its own clock (robot_server's 50 Hz loop paces the
// simulation): the chain plays there too. One minute of wall time.
TEST(MatchPlay, InRealtimeOneVersusZeroScoresWithinOneMinute) {
  const auto r = runOmniMatch("1v0_realtime", "--size 1v0 --minutes 1 --seed 1 --realtime");
  ASSERT_TRUE(r.contains("score")) << r.dump();
  EXPECT_TRUE(r["realtime"].get<bool>()) << r.dump();
  EXPECT_GE(r["score"]["team0"].get<int>(), 1) << r.dump();
}

TEST(MatchPlay, ARobotStackStartedLateLearnsTheCurrentGameState) {
  test::DomainSlot slot;
  tools::MatchSetup setup = testSetup(slot.offset(), "late", "1v1");
  // Until the late robot's stack is up, every tick waits 20 ms for its board, then goes on.
  setup.launch.field_overrides.push_back("field_sim.lockstep_timeout_ms=20");
  setup.launch.field_overrides.push_back("field_sim.startup_timeout_ms=3000");
  dds::Participant field(dds::fieldDomain(slot.offset()));
  dds::Participant team0(dds::teamDomain(0, slot.offset()));
  TruthReader truth(field, dds::TopicId::SimTruth);
  StateReader bridge_state(team0, dds::TopicId::RefereeState);
  Referee referee(field);
  tools::MatchLauncher match(setup);
  startRefereedField(match);
  const tools::SimRobot& late = setup.launch.robots.at(0);  // team 0's robot
  ASSERT_EQ(late.team, 0);
  match.startRobot(setup.launch.robots.at(1));

  // The game runs without team 0's stack: kick-off for team 0 (team 1's robot positions itself;
  // the ball waits on the centre spot, which nobody may touch before START).
  bool kicked_off = false;
  double t = follow(truth, 1e9, 300s, match, [&](const msg::SimTruth& s) {
    const double now = simSeconds(s);
    if (!kicked_off && now > 0.5) {
      referee.call(msg::COMMAND_KICKOFF, 0, now);
      kicked_off = true;
    }
    return now < 4.0;
  });
  ASSERT_TRUE(kicked_off && t >= 4.0) << "the simulation stalled at " << t << " s; exited: " << exitedList(match);
  // The bridge's state now: KICKOFF for team 0, connected.
  std::optional<msg::RefereeState> current;
  for (int i = 0; i < 100 && !(current && current->last_command() == msg::COMMAND_KICKOFF); ++i) {
    bridge_state.waitForData(100ms);
    for (const auto& s : bridge_state.takeAll()) current = s;
  }
  ASSERT_TRUE(current.has_value());
  ASSERT_EQ(current->last_command(), msg::COMMAND_KICKOFF);

  test::RobotProbe probe(late.team, late.robot, slot.offset());
  match.startRobot(late);
  std::optional<msg::RefereeState> learned;
  double first_x = 0.0, first_y = 0.0, moved = 0.0, to_ball = 1e9;
  std::optional<double> first_seen;
  std::string where;  // the late robot and the ball at the end, for the failure message
  t = follow(truth, 1e9, 300s, match, [&](const msg::SimTruth& s) {
    const double now = simSeconds(s);
    probe.poll();
    learned = probe.referee();
    for (const auto& r : s.robots()) {
      if (r.team() != late.team || r.robot() != late.robot) continue;
      if (!first_seen) {
        first_seen = now;
        first_x = r.pose().x();
        first_y = r.pose().y();
      }
      moved = std::max(moved, std::hypot(r.pose().x() - first_x, r.pose().y() - first_y));
      to_ball = ballDistance(s, r);
      std::ostringstream w;
      w << "robot at (" << r.pose().x() << ", " << r.pose().y() << ", " << r.pose().theta() << "), ball at ("
        << s.ball_position().x() << ", " << s.ball_position().y() << ") at " << now << " s";
      where = w.str();
    }
    return !(first_seen && now > *first_seen + 15.0 && learned);
  });
  ASSERT_TRUE(learned.has_value()) << "the late robot's domain never got referee/state (sim " << t << " s)";
  // The same state as the bridge's: nothing was sent after the kick-off, so nothing may differ.
  EXPECT_EQ(learned->last_command(), current->last_command());
  EXPECT_EQ(learned->command_counter(), current->command_counter());
  EXPECT_EQ(learned->command_target_team(), current->command_target_team());
  EXPECT_EQ(learned->stage(), current->stage());
  EXPECT_EQ(learned->score(), current->score());
  EXPECT_TRUE(learned->connected());
  // ... and its tactics plays it: under STOP (what it holds without a state) it would stand;
  // for its own kick-off it goes to the ball (2.9 m away at the start).
  EXPECT_GT(moved, 0.5) << "the late robot did not move in 15 simulated seconds: " << where << "\n"
                        << probe.describe();
  EXPECT_LT(to_ball, 1.0) << "the late robot did not take its kick-off position: " << where;
  EXPECT_EQ(exitedList(match), "none");
}

}  // namespace
}  // namespace omni

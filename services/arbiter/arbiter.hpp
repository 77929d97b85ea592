#pragma once
// The arbiter: a simulated human MSL referee. step() takes each sim/truth sample (ground truth
// of one tick) and returns the referee calls (arbiter/call), the ball placements (sim/control)
// and, when due, the match report (arbiter/report). Its only time is sim_time_ns. No DDS.
//
// The game, in calls (each call one ArbiterCall, seq +1):
//   start       start_delay_s after the first sample:  KICKOFF(first) FIRST_HALF      (ball at the centre)
//   set piece   positioned or setpiece_timeout_s:      START
//   goal        STOP GOAL(scorer);   restart_delay_s later: KICKOFF(other)            (ball at the centre)
//   ball out    STOP;                restart_delay_s later: THROWIN | GOALKICK | CORNER(team) (ball at the spot)
//   stuck ball  STOP;                restart_delay_s later: DROP_BALL                 (ball moved inside)
//   half over   [STOP] HALF_TIME;   (STOP unless stopped already)
//                  half_break_s later:    KICKOFF(other) SECOND_HALF (ball at the centre)
//   match over  [STOP] END_GAME GAME_OVER; finished
// Positioned: every robot slower than still_speed for still_s since the call and (for a team's
// set piece) no opponent within setpiece_distance_m of the ball. A half lasts half_minutes of
// simulated time from its first START (stoppages included). Goal side +1 (the goal at +x) is a
// goal for team 0, whoever touched the ball last. Out over a touch line: throw-in for the team
// that did not touch it last (nobody touched it: drop ball at the out point, moved inside).
// Over a goal line: corner for the attackers if the defenders touched it last, otherwise (the
// attackers, or nobody) goal kick for the defenders. A stuck ball: it moved less than
// stuck_distance_m in stuck_s, or robots of both teams stayed within scrum_distance_m of it
// for scrum_s. Goal and out events outside play (a set piece pushed out before START) are
// ignored; the stuck rule then restarts the game. Kicks count as shots in the halves.
//
// Bad samples (truthProblem(), or a time not after the last accepted one) change nothing and
// are reported in Output::rejected.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arbiter/arbiter_config.hpp"
#include "arbiter/field_rules.hpp"
#include "arbiter/match_stats.hpp"
#include "arbiter/violation_watch.hpp"
#include "msg/match.h"
#include "msg/sim.h"

namespace omni::arbiter {

inline constexpr std::uint8_t kNoTeam = 255;

/// Where the game is between calls.
enum class Phase {
  kPreGame,   ///< waiting for the start delay
  kStopped,   ///< STOP given; the restart follows after restart_delay_s
  kSetPiece,  ///< a set piece (or drop ball) called; START follows when positioned
  kInPlay,    ///< START given
  kHalfTime,  ///< HALF_TIME given; the second half's kick-off follows after half_break_s
  kFinished,  ///< END_GAME given
};

class Arbiter {
 public:
  struct Output {
    std::vector<msg::ArbiterCall> calls;
    std::vector<msg::SimControl> placements;
    std::optional<msg::MatchReport> report;
    std::optional<std::string> rejected;  ///< why the sample was dropped
  };

  explicit Arbiter(ArbiterConfig config);

  Output step(const msg::SimTruth& truth);

  /// The match so far.
  msg::MatchReport report() const;
  Phase phase() const { return phase_; }
  const MatchStats& stats() const { return stats_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }

 private:
  struct Restart {
    msg::RefereeCommand command = msg::COMMAND_NONE;
    std::uint8_t team = kNoTeam;
    Point ball;
  };

  void call(Output& out, msg::RefereeCommand command, std::uint8_t team = kNoTeam);
  void place(Output& out, Point ball);
  void enter(Phase phase);
  void stop(Output& out, Restart restart);
  void setPiece(Output& out, const Restart& restart);
  void startPlay(Output& out, const msg::SimTruth& truth);
  void handleEvents(Output& out, const msg::SimTruth& truth);
  void handleOut(Output& out, const msg::SimEvent& event);
  void watchPlay(Output& out, const msg::SimTruth& truth);
  void endHalf(Output& out);
  bool positioned(const msg::SimTruth& truth) const;
  bool inHalf() const;

  ArbiterConfig config_;
  ViolationWatch watch_;
  MatchStats stats_;

  std::optional<std::int64_t> first_ns_;
  std::optional<std::int64_t> last_ns_;
  std::int64_t now_ns_ = 0;
  Phase phase_ = Phase::kPreGame;
  std::int64_t phase_since_ns_ = 0;
  msg::RefereeStage stage_ = msg::STAGE_PRE_GAME;
  msg::RefereeCommand last_command_ = msg::COMMAND_NONE;
  int half_ = 0;
  std::optional<std::int64_t> half_start_ns_;
  Restart pending_;
  std::uint8_t set_piece_owner_ = kNoTeam;
  std::int64_t last_moving_ns_ = 0;
  Point stuck_anchor_;
  std::int64_t stuck_since_ns_ = 0;
  std::optional<std::int64_t> scrum_since_ns_;
  bool finished_ = false;

  std::uint32_t call_seq_ = 0;
  std::uint32_t control_seq_ = 0;
  bool dirty_ = true;
  std::optional<std::int64_t> last_report_ns_;
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace omni::arbiter

#include "arbiter/arbiter.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "arbiter/truth_checks.hpp"

namespace omni::arbiter {
namespace {

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }
Point ballOf(const msg::SimTruth& t) { return {t.ball_position().x(), t.ball_position().y()}; }
std::uint8_t other(int team) { return static_cast<std::uint8_t>(1 - team); }

}  // namespace

Arbiter::Arbiter(ArbiterConfig config) : config_(std::move(config)), watch_(config_) {}

Arbiter::Output Arbiter::step(const msg::SimTruth& truth) {
  Output out;
  if (auto problem = truthProblem(truth)) {
    ++rejected_;
    out.rejected = std::move(problem);
    return out;
  }
  const std::int64_t t = truth.sim_time_ns();
  if (last_ns_ && t <= *last_ns_) {
    ++rejected_;
    out.rejected = "sim_time_ns " + std::to_string(t) + " not after " + std::to_string(*last_ns_);
    return out;
  }
  ++accepted_;
  const std::int64_t dt = last_ns_ ? t - *last_ns_ : 0;
  last_ns_ = t;
  now_ns_ = t;
  if (!first_ns_) first_ns_ = t;
  const std::uint64_t counts_before = stats_.countTotal();

  std::array<bool, 2> holding{};
  for (const msg::RobotTruth& r : truth.robots()) {
    if (r.holds_ball()) holding.at(r.team()) = true;
    if (std::hypot(r.velocity().vx(), r.velocity().vy()) > config_.still_speed) last_moving_ns_ = t;
  }
  if (phase_ == Phase::kInPlay) stats_.play(dt, holding);  // the interval up to this sample
  if (holding[0] != holding[1]) stats_.control(holding[0] ? 0 : 1);

  handleEvents(out, truth);
  watch_.outside(truth, inHalf(), stats_);
  watch_.holding(truth, t, phase_ == Phase::kInPlay, stats_);
  if (phase_ == Phase::kSetPiece && set_piece_owner_ != kNoTeam &&
      t - phase_since_ns_ >= toNs(config_.setpiece_grace_s)) {
    watch_.setPieceDistance(truth, set_piece_owner_, stats_);
  }
  const bool half_running = phase_ == Phase::kInPlay || phase_ == Phase::kStopped || phase_ == Phase::kSetPiece;
  if (half_running && half_start_ns_ && t - *half_start_ns_ >= toNs(config_.half_minutes * 60.0)) endHalf(out);

  const std::int64_t in_phase = t - phase_since_ns_;
  switch (phase_) {
    case Phase::kPreGame:
      if (t - *first_ns_ >= toNs(config_.start_delay_s)) {
        half_ = 1;
        setPiece(out, {msg::COMMAND_KICKOFF, static_cast<std::uint8_t>(config_.first_kickoff), {}});
        call(out, msg::COMMAND_FIRST_HALF);
      }
      break;
    case Phase::kStopped:
      if (in_phase >= toNs(config_.restart_delay_s)) setPiece(out, pending_);
      break;
    case Phase::kSetPiece:
      if (in_phase >= toNs(config_.setpiece_timeout_s) || positioned(truth)) startPlay(out, truth);
      break;
    case Phase::kInPlay:
      watchPlay(out, truth);
      break;
    case Phase::kHalfTime:
      if (in_phase >= toNs(config_.half_break_s)) {
        half_ = 2;
        setPiece(out, {msg::COMMAND_KICKOFF, other(config_.first_kickoff), {}});
        call(out, msg::COMMAND_SECOND_HALF);
      }
      break;
    case Phase::kFinished:
      break;
  }

  if (dirty_ || stats_.countTotal() != counts_before || !last_report_ns_ ||
      t - *last_report_ns_ >= toNs(config_.report_period_s)) {
    out.report = report();
    last_report_ns_ = t;
    dirty_ = false;
  }
  return out;
}

msg::MatchReport Arbiter::report() const {
  msg::MatchReport r;
  r.sim_time_ns(now_ns_);
  r.stage(stage_);
  r.last_command(last_command_);
  stats_.fill(r);
  r.finished(finished_);
  return r;
}

void Arbiter::call(Output& out, msg::RefereeCommand command, std::uint8_t team) {
  msg::ArbiterCall c;
  c.seq(++call_seq_);
  c.sim_time_ns(now_ns_);
  c.command(command);
  c.target_team(team);
  c.robot(0);
  out.calls.push_back(c);
  last_command_ = command;
  switch (command) {
    case msg::COMMAND_FIRST_HALF: stage_ = msg::STAGE_FIRST_HALF; break;
    case msg::COMMAND_SECOND_HALF: stage_ = msg::STAGE_SECOND_HALF; break;
    case msg::COMMAND_HALF_TIME: stage_ = msg::STAGE_HALF_TIME; break;
    case msg::COMMAND_END_GAME:
    case msg::COMMAND_GAME_OVER: stage_ = msg::STAGE_POST_GAME; break;
    default: break;
  }
  dirty_ = true;
}

void Arbiter::place(Output& out, Point ball) {
  msg::SimControl c;
  c.seq(++control_seq_);
  c.kind(msg::SIM_CONTROL_PLACE_BALL);
  c.position().x(ball.x);
  c.position().y(ball.y);
  c.velocity().x(0.0);
  c.velocity().y(0.0);
  c.team(kNoTeam);
  c.robot(0);
  out.placements.push_back(c);
}

void Arbiter::enter(Phase phase) {
  phase_ = phase;
  phase_since_ns_ = now_ns_;
  dirty_ = true;
}

void Arbiter::stop(Output& out, Restart restart) {
  call(out, msg::COMMAND_STOP);
  pending_ = restart;
  enter(Phase::kStopped);
}

void Arbiter::setPiece(Output& out, const Restart& restart) {
  place(out, restart.ball);
  call(out, restart.command, restart.team);
  set_piece_owner_ = restart.team;
  watch_.beginSetPiece();
  enter(Phase::kSetPiece);
}

void Arbiter::startPlay(Output& out, const msg::SimTruth& truth) {
  call(out, msg::COMMAND_START);
  enter(Phase::kInPlay);
  if (!half_start_ns_) half_start_ns_ = now_ns_;
  set_piece_owner_ = kNoTeam;
  stuck_anchor_ = ballOf(truth);
  stuck_since_ns_ = now_ns_;
  scrum_since_ns_.reset();
}

void Arbiter::handleEvents(Output& out, const msg::SimTruth& truth) {
  for (const msg::SimEvent& e : truth.events()) {
    switch (e.kind()) {
      case msg::SIM_EVENT_KICK:
        stats_.control(e.team());
        if (inHalf()) stats_.shot(e.team());
        break;
      case msg::SIM_EVENT_COLLISION:
        if (inHalf()) watch_.collision(e, truth, stats_);
        break;
      case msg::SIM_EVENT_GOAL:
        if (phase_ == Phase::kInPlay) {
          const int scorer = e.goal_side() > 0 ? 0 : 1;
          stats_.goal(scorer);
          call(out, msg::COMMAND_STOP);
          call(out, msg::COMMAND_GOAL, static_cast<std::uint8_t>(scorer));
          pending_ = {msg::COMMAND_KICKOFF, other(scorer), {}};
          enter(Phase::kStopped);
        }
        break;
      case msg::SIM_EVENT_BALL_OUT:
        if (phase_ == Phase::kInPlay) handleOut(out, e);
        break;
      default:
        break;
    }
  }
}

void Arbiter::handleOut(Output& out, const msg::SimEvent& e) {
  const Point p{e.position().x(), e.position().y()};
  const int last = e.team();
  if (classifyOut(config_.field, p) == OutLine::kTouchLine) {
    if (last == kNoTeam) {
      stop(out, {msg::COMMAND_DROP_BALL, kNoTeam, movedInside(config_.field, p, config_.drop_inset_m)});
    } else {
      stop(out, {msg::COMMAND_THROWIN, other(last), throwInSpot(config_.field, p, config_.placement_inset_m)});
    }
    return;
  }
  const std::uint8_t defender = defenderOf(p.x);
  if (last == defender) {
    stop(out, {msg::COMMAND_CORNER, other(defender), cornerSpot(config_.field, p, config_.placement_inset_m)});
  } else {
    stop(out, {msg::COMMAND_GOALKICK, defender, goalKickSpot(config_.field, p)});
  }
}

void Arbiter::watchPlay(Output& out, const msg::SimTruth& truth) {
  const Point ball = ballOf(truth);
  if (distance(ball, stuck_anchor_) >= config_.stuck_distance_m) {
    stuck_anchor_ = ball;
    stuck_since_ns_ = now_ns_;
  }
  std::array<bool, 2> near{};
  for (const msg::RobotTruth& r : truth.robots()) {
    if (distance({r.pose().x(), r.pose().y()}, ball) <= config_.scrum_distance_m) near.at(r.team()) = true;
  }
  if (near[0] && near[1]) {
    if (!scrum_since_ns_) scrum_since_ns_ = now_ns_;
  } else {
    scrum_since_ns_.reset();
  }
  const bool stuck = now_ns_ - stuck_since_ns_ >= toNs(config_.stuck_s);
  const bool scrum = scrum_since_ns_ && now_ns_ - *scrum_since_ns_ >= toNs(config_.scrum_s);
  if (stuck || scrum) stop(out, {msg::COMMAND_DROP_BALL, kNoTeam, movedInside(config_.field, ball, config_.drop_inset_m)});
}

void Arbiter::endHalf(Output& out) {
  half_start_ns_.reset();
  if (phase_ != Phase::kStopped) call(out, msg::COMMAND_STOP);  // not stopped already
  if (half_ >= config_.halves) {
    call(out, msg::COMMAND_END_GAME);
    call(out, msg::COMMAND_GAME_OVER);
    finished_ = true;
    enter(Phase::kFinished);
  } else {
    call(out, msg::COMMAND_HALF_TIME);
    enter(Phase::kHalfTime);
  }
}

bool Arbiter::positioned(const msg::SimTruth& truth) const {
  const std::int64_t still_since = std::max(phase_since_ns_, last_moving_ns_);
  if (now_ns_ - still_since < toNs(config_.still_s)) return false;
  return set_piece_owner_ == kNoTeam || watch_.opponentsClear(truth, set_piece_owner_);
}

bool Arbiter::inHalf() const { return stage_ == msg::STAGE_FIRST_HALF || stage_ == msg::STAGE_SECOND_HALF; }

}  // namespace omni::arbiter

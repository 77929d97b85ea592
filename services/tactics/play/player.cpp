#include "tactics/play/player.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "tactics/play/input_checks.hpp"
#include "tactics/play/set_pieces.hpp"
#include "tactics/tactics.hpp"

namespace omni::tactics::play {
namespace {

const PlayParams& validated(const PlayParams& p) {
  p.validate();
  return p;
}

// A valid estimate that cannot be the ball (far outside the field, or faster than any kick)
// is taken as no estimate: a diverging tracker must not send the robot chasing a ghost.
BallView ballOf(const msg::BallEstimate& b, const FieldDims& field) {
  BallView v;
  v.valid = b.valid();
  if (v.valid) {
    v.position = {b.position().x(), b.position().y()};
    v.velocity = {b.velocity().x(), b.velocity().y()};
    v.confidence = b.confidence();
    v.valid = std::abs(v.position.x()) <= field.length / 2.0 + kBallBeyondField &&
              std::abs(v.position.y()) <= field.width / 2.0 + kBallBeyondField &&
              v.velocity.norm() <= kMaxBallSpeed;
  }
  return v;
}

msg::Vec2 toMsg(const Vec2& v) {
  msg::Vec2 out;
  out.x(v.x());
  out.y(v.y());
  return out;
}

}  // namespace

std::optional<BallView> teamBall(const BallView& own, int own_robot,
                                 const std::vector<MateView>& mates) {
  std::optional<BallView> best;
  int best_robot = 0;
  const auto consider = [&](const BallView& b, int robot) {
    if (!b.valid) return;
    if (!best || b.confidence > best->confidence ||
        (b.confidence == best->confidence && robot < best_robot)) {
      best = b;
      best_robot = robot;
    }
  };
  consider(own, own_robot);
  for (const MateView& m : mates) consider(m.ball, m.robot);
  return best;
}

Player::Player(PlayParams params, frame::HealthStats& health)
    : params_(validated(params)),
      health_(health),
      side_(Side::ofTeam(params_.team, params_.field)),
      game_(params_.team),
      roles_(params_.goalkeeper_id, params_.role_margin, params_.role_hold_ns),
      motion_(params_),
      navigator_(params_.field),
      goalkeeper_(params_),
      attacker_(params_) {}

std::optional<std::string> Player::updateReferee(const msg::RefereeState& state) {
  if (auto bad = checkReferee(state)) {
    health_.count(frame::kInvalidMessages);
    return bad;
  }
  referee_ = state;
  if (game_.update(state)) state_changed_ = true;
  return std::nullopt;
}

std::optional<std::string> Player::updateMate(const msg::TeamMateState& mate) {
  if (auto bad = checkMate(mate, params_.team, params_.robot)) {
    health_.count(frame::kInvalidMessages);
    return bad;
  }
  const auto it = mates_.find(mate.robot());
  if (it != mates_.end() && mate.stamp_ns() < it->second.stamp_ns()) {
    health_.count(frame::kDroppedMessages);
    return "team mate " + std::to_string(mate.robot()) + " state older than the one held";
  }
  mates_[mate.robot()] = mate;
  return std::nullopt;
}

PlayerOutput Player::step(const msg::WorldModel& world, std::span<const msg::RefereeState> referee,
                          std::span<const msg::TeamMateState> mates) {
  std::vector<std::string> rejected;
  for (const msg::RefereeState& r : referee) {
    if (auto bad = updateReferee(r)) rejected.push_back(std::move(*bad));
  }
  for (const msg::TeamMateState& m : mates) {
    if (auto bad = updateMate(m)) rejected.push_back(std::move(*bad));
  }
  PlayerOutput out = step(world);
  rejected.insert(rejected.end(), std::make_move_iterator(out.rejected.begin()),
                  std::make_move_iterator(out.rejected.end()));
  out.rejected = std::move(rejected);
  return out;
}

Situation Player::situation(const msg::WorldModel& world) {
  Situation s;
  s.side = side_;
  s.stamp_ns = world.stamp_ns();
  const msg::Pose2D& p = world.pose().pose();
  s.pose = {p.x(), p.y(), core::wrapAngle(p.theta())};
  if (started_) {
    const double dt = static_cast<double>(world.stamp_ns() - last_stamp_ns_) / 1e9;
    s.measured_omega = core::angleDiff(s.pose.theta, last_pose_.theta) / dt;
    s.dt = std::min(dt, kMaxStepS);
  }
  for (const auto& [robot, m] : mates_) {
    if (m.stamp_ns() < world.stamp_ns() - params_.mate_timeout_ns) continue;
    MateView v;
    v.robot = robot;
    v.pose = {m.pose().x(), m.pose().y(), m.pose().theta()};
    v.ball = ballOf(m.ball(), params_.field);
    v.role = m.role();
    v.stamp_ns = m.stamp_ns();
    s.mates.push_back(v);
  }
  for (const msg::ObstacleEstimate& o : world.obstacles()) {
    s.obstacles.push_back({{o.position().x(), o.position().y()}, o.radius()});
  }
  // The own estimate (in the own frame, which catching and dribbling need) while it is
  // trusted; otherwise the team's most confident one.
  const BallView own = ballOf(world.ball(), params_.field);
  s.ball_seen_by_self = own.valid;
  if (own.valid && own.confidence >= kTrustedBallConfidence) {
    s.ball = own;
  } else if (const auto team = teamBall(own, params_.robot, s.mates)) {
    s.ball = *team;
  }
  return s;
}

bool Player::selfPenalized() const {
  return referee_ && penalized(*referee_, params_.team, params_.robot);
}

void Player::assignRoles(const Situation& s) {
  RoleQuery q;
  q.now_ns = s.stamp_ns;
  q.own_goal = side_.ownGoal();
  q.members.push_back({params_.robot, s.pose.position()});
  for (const MateView& m : s.mates) {
    if (referee_ && penalized(*referee_, params_.team, m.robot)) continue;
    q.members.push_back({m.robot, m.pose.position()});
  }
  const BallView own = s.ball_seen_by_self ? s.ball : BallView{};
  if (const auto ball = teamBall(own, params_.robot, s.mates)) q.ball = ball->position;
  // The slots: where each role of the formation goes now (the set-piece placement while a
  // restart is prepared or the opponents' restart is pending).
  const Vec2 ball = q.ball.value_or(Vec2::Zero());
  const std::vector<msg::Role> roles = formation(roles_.fieldPlayers(q.members));
  const int defenders = static_cast<int>(std::count(roles.begin(), roles.end(), msg::ROLE_DEFENDER));
  const PlayState& st = game_.state();
  const bool placing = st.phase == Phase::kPrepare ||
                       (st.phase == Phase::kPlaying && st.piece != SetPiece::kNone && !st.ours);
  int defender = 0;
  for (const msg::Role r : roles) {
    RoleSlot slot{r, ball};
    const int index = r == msg::ROLE_DEFENDER ? defender++ : 0;
    if (placing) {
      PlacementQuery pq;
      pq.role = r;
      pq.piece = st.piece;
      pq.ours = st.phase == Phase::kPrepare && st.ours;
      pq.ball = ball;
      pq.defender_index = index;
      pq.defender_count = std::max(defenders, 1);
      slot.position = setPiecePlacement(params_, side_, pq).position;
    } else if (r == msg::ROLE_SUPPORTER) {
      slot.position = supporterPosition(side_, ball, std::nullopt);
    } else if (r == msg::ROLE_DEFENDER) {
      slot.position = defenderPosition(side_, ball, index, std::max(defenders, 1));
    }
    q.slots.push_back(slot);
  }
  roles_.assign(q);
}

std::optional<Vec2> Player::attackerPosition(const Situation& s) const {
  for (const auto& [robot, role] : roles_.current()) {
    if (role != msg::ROLE_ATTACKER) continue;
    if (robot == params_.robot) return s.pose.position();
    if (const MateView* m = s.mate(robot)) return m->pose.position();
  }
  return std::nullopt;
}

BehaviourOutput Player::standStill(const Situation& s) const {
  BehaviourOutput out;
  out.command = motion_.stop(s.pose, s.dt);
  out.intention = msg::INTENTION_IDLE;
  out.target = s.pose.position();
  return out;
}

BehaviourOutput Player::place(const Situation& s, SetPiece piece, bool ours) {
  std::optional<Vec2> ball;
  if (s.ball.valid) ball = s.ball.position;
  else if (piece == SetPiece::kKickOff) ball = Vec2::Zero();
  if (!ball) return standStill(s);
  PlacementQuery q;
  q.role = role();
  q.piece = piece;
  q.ours = ours;
  q.ball = *ball;
  q.robot = s.pose.position();
  q.attacker = attackerPosition(s);
  int index = 0;
  int count = 0;
  for (const auto& [robot, r] : roles_.current()) {
    if (r != msg::ROLE_DEFENDER) continue;
    if (robot < params_.robot) ++index;
    ++count;
  }
  q.defender_index = index;
  q.defender_count = std::max(count, 1);
  const Placement p = setPiecePlacement(params_, side_, q);
  BehaviourOutput out;
  out.intention = p.intention;
  out.target = p.position;
  out.command = q.role == msg::ROLE_GOALKEEPER
                    ? motion_.goTo(s.pose, s.measured_omega, p.position, p.heading,
                                   params_.max_speed, s.dt)
                    : navigateTo(s, navigator_, motion_, p.position, p.heading, params_.max_speed,
                                 p.keep_out);
  return out;
}

BehaviourOutput Player::behave(const Situation& s) {
  if (selfPenalized()) return standStill(s);
  const PlayState& st = game_.state();
  switch (st.phase) {
    case Phase::kStopped:
      return standStill(s);
    case Phase::kPark: {
      BehaviourOutput out;
      out.target = parkPosition(side_, params_.robot);
      out.intention = msg::INTENTION_MOVE;
      out.command = navigateTo(s, navigator_, motion_, out.target, std::numbers::pi / 2.0,
                               params_.max_speed);
      return out;
    }
    case Phase::kPrepare:
      return place(s, st.piece, st.ours);
    case Phase::kPlaying:
      break;
  }
  const msg::Role r = role();
  if (st.piece != SetPiece::kNone && !st.ours && r != msg::ROLE_GOALKEEPER) {
    return place(s, st.piece, false);
  }
  switch (r) {
    case msg::ROLE_GOALKEEPER:
      return goalkeeper_.step(s, motion_);
    case msg::ROLE_ATTACKER:
      return attacker_.step(s, {.must_pass = st.piece != SetPiece::kNone && st.ours}, navigator_,
                            motion_);
    case msg::ROLE_SUPPORTER:
    case msg::ROLE_DEFENDER: {
      if (!s.ball.valid) {
        BehaviourOutput out;
        out.target = s.pose.position();
        out.intention = msg::INTENTION_IDLE;
        out.command = motion_.goTo(s.pose, s.measured_omega, out.target,
                                   std::atan2(-s.pose.y, -s.pose.x), params_.max_speed, s.dt);
        return out;
      }
      if (r == msg::ROLE_SUPPORTER) {
        if (const auto point = receivePoint(s, params_.ball_distance)) {
          return receiveBall(s, *point, params_, motion_);
        }
      }
      if (st.piece != SetPiece::kNone && st.ours && r == msg::ROLE_SUPPORTER) {
        return place(s, st.piece, true);  // stay at the receiving position
      }
      int index = 0;
      int count = 0;
      for (const auto& [robot, role] : roles_.current()) {
        if (role != msg::ROLE_DEFENDER) continue;
        if (robot < params_.robot) ++index;
        ++count;
      }
      BehaviourOutput out;
      out.target = r == msg::ROLE_SUPPORTER
                       ? supporterPosition(side_, s.ball.position, attackerPosition(s))
                       : defenderPosition(side_, s.ball.position, index, std::max(count, 1));
      out.intention = r == msg::ROLE_SUPPORTER ? msg::INTENTION_RECEIVE : msg::INTENTION_BLOCK;
      out.command = navigateTo(s, navigator_, motion_, out.target,
                               headingTo(s.pose.position(), s.ball.position), params_.max_speed);
      return out;
    }
    default:
      return standStill(s);
  }
}

void Player::trackRestart(const Situation& s, bool kicked) {
  const PlayState& st = game_.state();
  if (st.phase != Phase::kPlaying || st.piece == SetPiece::kNone) {
    restart_since_ns_.reset();
    restart_ball_.reset();
    restart_moved_cycles_ = 0;
    return;
  }
  if (!restart_since_ns_) restart_since_ns_ = s.stamp_ns;
  if (!restart_ball_ && s.ball.valid) restart_ball_ = s.ball.position;
  const bool away = restart_ball_ && s.ball.valid &&
                    (s.ball.position - *restart_ball_).norm() > kRestartMove;
  restart_moved_cycles_ = away ? restart_moved_cycles_ + 1 : 0;
  if (restart_moved_cycles_ >= kRestartMoveCycles || kicked ||
      s.stamp_ns - *restart_since_ns_ >= params_.restart_wait_ns) {
    game_.restartTaken();
    restart_since_ns_.reset();
    restart_ball_.reset();
    restart_moved_cycles_ = 0;
  }
}

PlayerOutput Player::step(const msg::WorldModel& world) {
  PlayerOutput out;
  if (auto bad = checkWorld(world, params_.team, params_.robot)) {
    health_.count(frame::kInvalidMessages);
    out.rejected.push_back(std::move(*bad));
    return out;
  }
  if (started_ && world.stamp_ns() <= last_stamp_ns_) {
    health_.count(frame::kInvalidMessages);
    out.rejected.push_back("stamp " + std::to_string(world.stamp_ns()) + " ns not after " +
                           std::to_string(last_stamp_ns_) + " ns");
    return out;
  }
  const Situation s = situation(world);
  started_ = true;
  last_stamp_ns_ = world.stamp_ns();
  last_pose_ = s.pose;
  if (state_changed_) {
    state_changed_ = false;
    restart_since_ns_.reset();
    restart_ball_.reset();
  }

  assignRoles(s);
  BehaviourOutput b = behave(s);
  trackRestart(s, b.kick > 0 && role() == msg::ROLE_ATTACKER);
  if (b.command.unsafe) {
    health_.count(kUnsafeCommands);
    out.rejected.push_back("command outside the wheel limit; sending zero");
  }
  motion_.commit(b.command);

  msg::DriveCommand drive;
  drive.robot(static_cast<std::uint8_t>(params_.robot));
  drive.seq(++seq_);
  drive.stamp_ns(world.stamp_ns());
  drive.vx(b.command.velocity.x());
  drive.vy(b.command.velocity.y());
  drive.omega(b.command.velocity.z());
  drive.kick_strength(static_cast<std::uint8_t>(std::clamp(b.kick, 0, int{msg::KICK_MAX})));
  out.drive = drive;

  if (!last_intent_ns_ || world.stamp_ns() - *last_intent_ns_ >= params_.intent_period_ns) {
    last_intent_ns_ = world.stamp_ns();
    msg::TeamIntent intent;
    intent.robot(static_cast<std::uint8_t>(params_.robot));
    intent.stamp_ns(world.stamp_ns());
    intent.role(role());
    intent.intention(b.intention);
    intent.target(toMsg(b.target.allFinite() ? b.target : s.pose.position()));
    out.intent = intent;
  }
  return out;
}

}  // namespace omni::tactics::play

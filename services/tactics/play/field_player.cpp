#include "tactics/play/field_player.hpp"

#include <algorithm>
#include <cmath>

namespace omni::tactics::play {
namespace {

constexpr double kSearchTurnRate = 1.0;  // [rad/s] looking for the ball
constexpr double kBallKeepOut = 0.12;    // ball disc radius for the planner [m]

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

Attacker::Attacker(const PlayParams& params) : params_(params), dribbler_(params) {}

Vec2 approachDirection(const Side& side, const Vec2& ball) {
  Vec2 u = side.opponentGoal() - ball;
  const double hl = side.field.length / 2.0 - kLineBand;
  const double hw = side.field.width / 2.0 - kLineBand;
  // Near a line, never push the ball across it: drop the outward part (beside the goal only,
  // at an end line).
  if ((ball.y() > hw && u.y() > 0.0) || (ball.y() < -hw && u.y() < 0.0)) u.y() = 0.0;
  if (std::abs(ball.y()) > side.field.goal_width / 2.0 &&
      ((ball.x() > hl && u.x() > 0.0) || (ball.x() < -hl && u.x() < 0.0))) {
    u.x() = 0.0;
  }
  if (u.norm() < 1e-6) u = -ball;  // towards the centre spot
  if (u.norm() < 1e-6) u = Vec2(side.sign, 0.0);
  return u.normalized();
}

Vec2 Attacker::approachPoint(const Side& side, const Vec2& ball) const {
  return side.clampInside(ball - approachDirection(side, ball) * params_.approach_distance, 0.2);
}

std::optional<Vec2> Attacker::shotTarget(const Situation& s) const {
  const Vec2 goal = s.side.opponentGoal();
  const double half = s.side.field.goal_width / 2.0 - kShotPostMargin;
  std::optional<Vec2> best;
  double best_score = -1e9;
  constexpr int kSamples = 9;
  for (int k = 0; k < kSamples; ++k) {
    const Vec2 aim(goal.x(), -half + 2.0 * half * k / (kSamples - 1));
    const double clearance = laneClearance(s.obstacles, s.ball.position, aim);
    if (clearance <= 0.05) continue;
    const double turn = std::abs(core::angleDiff(headingTo(s.pose.position(), aim), s.pose.theta));
    const double score = std::min(clearance, 0.5) - 0.1 * turn;
    if (score > best_score) {
      best_score = score;
      best = aim;
    }
  }
  return best;
}

bool Attacker::alignedWithFreeGoal(const Situation& s) const {
  const Vec2 goal = s.side.opponentGoal();
  const Vec2 dir = core::unitVector(s.pose.theta);
  const double dx = goal.x() - s.ball.position.x();
  if (dir.x() * dx <= 1e-6) return false;  // not facing the goal line
  const double t = dx / dir.x();
  const Vec2 hit = s.ball.position + dir * t;
  if (std::abs(hit.y()) > s.side.field.goal_width / 2.0 - kShotPostMargin + 0.1) return false;
  return laneClearance(s.obstacles, s.ball.position, hit) > 0.0;
}

bool Attacker::passable(const Situation& s, const MateView& m) const {
  if (m.role == msg::ROLE_GOALKEEPER || m.robot == params_.goalkeeper_id) return false;
  const Vec2 p = m.pose.position();
  const double d = (p - s.ball.position).norm();
  if (d < 1.5 || d > 8.0) return false;
  return laneClearance(s.obstacles, s.ball.position, p, 0.5) > 0.1;
}

std::optional<PassTarget> Attacker::passTarget(const Situation& s) const {
  std::optional<PassTarget> best;
  double best_score = -1e9;
  for (const MateView& m : s.mates) {
    if (!passable(s, m)) continue;
    const Vec2 p = m.pose.position();
    const double d = (p - s.ball.position).norm();
    const double score = s.side.sign * p.x() - 0.2 * d;
    if (score > best_score) {
      best_score = score;
      best = PassTarget{m.robot, p};
    }
  }
  return best;
}

bool Attacker::obstacleAhead(const Situation& s) const {
  const Vec2 e = dribbler_.pointE().position(s.pose);
  const Vec2 dir = core::unitVector(s.pose.theta);
  for (const ObstacleView& o : s.obstacles) {
    const Vec2 r = o.position - e;
    const double along = r.dot(dir);
    if (along <= 0.0) continue;
    if (along - o.radius < kBlockDistance && std::abs(cross(dir, r)) < o.radius + 0.35) return true;
  }
  return false;
}

int Attacker::pokeStrength(const Situation& s) const {
  if (!kickAllowed(s) || !ballInKickRegion(s.ballLocal(), params_.ball_distance)) return 0;
  bool contested = false;
  for (const ObstacleView& o : s.obstacles) {
    contested = contested || (o.position - s.ball.position).norm() - o.radius < kContestExit;
  }
  if (!contested) return 0;
  const Vec2 goal = s.side.opponentGoal();
  if (std::abs(core::angleDiff(s.pose.theta, headingTo(s.ball.position, goal))) > kPokeAngle) {
    return 0;
  }
  const Vec2 ahead = s.ball.position + core::unitVector(s.pose.theta) * kPokeLane;
  if (laneClearance(s.obstacles, s.ball.position, ahead) <= 0.0) return 0;  // it would hit them
  if ((s.ball.position - goal).norm() <= params_.shoot_range && alignedWithFreeGoal(s)) {
    return params_.shoot_strength;
  }
  return std::min(kPokeStrength, params_.shoot_strength);
}

bool Attacker::kickAllowed(const Situation& s) const {
  return last_kick_ns_ < 0 || s.stamp_ns - last_kick_ns_ >= kKickCooldownNs;
}

BehaviourOutput Attacker::kickTowards(const Situation& s, const Vec2& aim, bool aligned,
                                      int strength, msg::Intention intention, const Motion& motion) {
  BehaviourOutput out;
  out.intention = intention;
  out.target = aim;
  out.command = dribbler_.aim(s, headingTo(s.pose.position(), aim), motion);
  if (aligned && kickAllowed(s) && ballInKickRegion(s.ballLocal(), params_.ball_distance)) {
    out.kick = strength;
    last_kick_ns_ = s.stamp_ns;
    kicked_ = true;
  }
  return out;
}

BehaviourOutput Attacker::catchBall(const Situation& s, Navigator& navigator, const Motion& motion) {
  if (const auto point = receivePoint(s, params_.ball_distance)) {
    return receiveBall(s, *point, params_, motion);
  }
  BehaviourOutput out;
  const Vec2 here = s.pose.position();
  const double reach_time = std::clamp((s.ball.position - here).norm() / 1.5, 0.0, 1.5);
  const Vec2 ball = predictBall(s.ball, reach_time, params_.rolling_deceleration);
  // The approach direction: from A to the ball. A lies on the line goal → ball unless the
  // field's edge clamped it (a ball at a line), then the robot comes in along A → ball.
  Vec2 a = approachPoint(s.side, ball);
  const Vec2 a_to_ball = ball - a;
  Vec2 u = a_to_ball.norm() > 0.1 ? Vec2(a_to_ball.normalized())
                                  : approachDirection(s.side, ball);
  // A contested ball: an obstacle right at it on the goal side would meet the robot head-on.
  // Come in from the side instead (the side kept while the contest lasts).
  const ObstacleView* rival = nullptr;
  for (const ObstacleView& o : s.obstacles) {
    if (!rival || (o.position - ball).norm() < (rival->position - ball).norm()) rival = &o;
  }
  const double limit = contest_side_ != 0 ? kContestExit : kContestEnter;
  if (rival && (rival->position - ball).norm() - rival->radius < limit &&
      (rival->position - ball).dot(u) > 0.0) {
    if (contest_side_ == 0) {
      const Vec2 left = core::rotate(u, kContestAngle);
      const Vec2 right = core::rotate(u, -kContestAngle);
      const auto room = [&](const Vec2& dir) {
        const Vec2 p = ball - dir * params_.approach_distance;
        return (p - rival->position).norm() - 2.0 * (s.side.clampInside(p, 0.2) - p).norm();
      };
      contest_side_ = room(left) >= room(right) ? 1 : -1;
    }
    u = core::rotate(u, contest_side_ * kContestAngle);
    a = s.side.clampInside(ball - u * params_.approach_distance, 0.2);
  } else {
    contest_side_ = 0;
  }
  const Vec2 r = here - ball;
  const double along = r.dot(u);
  const double lateral = std::abs(cross(u, r));
  const double facing = headingTo(here, s.ball.position);
  const bool lined_up = along < -0.1 && lateral < 0.2 &&
                        r.norm() < params_.approach_distance + 0.25 &&
                        std::abs(core::angleDiff(s.pose.theta, facing)) < 0.3;
  out.intention = msg::INTENTION_MOVE;
  if (lined_up) {
    const Vec2 d = s.ball.position - here;
    const double gap = d.norm() - params_.ball_distance;
    const double speed = std::clamp(gap * 2.0, 0.1, params_.capture_speed);
    const Vec2 v = s.ball.velocity + d.normalized() * speed;
    const double omega = motion.headingRate(s.pose, s.measured_omega, facing);
    out.command = motion.command(s.pose, v, omega, params_.max_acceleration, s.dt);
    out.target = s.ball.position;
    return out;
  }
  std::vector<core::CircleObstacle> keep_out{{ball, kBallKeepOut}};
  if ((s.ball.position - ball).norm() > 0.05) keep_out.push_back({s.ball.position, kBallKeepOut});
  out.target = a;
  out.command = navigateTo(s, navigator, motion, a, facing, params_.max_speed, keep_out);
  return out;
}

BehaviourOutput Attacker::step(const Situation& s, const AttackContext& context,
                               Navigator& navigator, const Motion& motion) {
  kicked_ = false;
  if (passing_to_ && (!has_ball_ || s.stamp_ns - pass_started_ns_ > kPassCommitNs)) {
    passing_to_.reset();
  }
  if (!s.ball.valid) {
    front_cycles_ = 0;
    has_ball_ = false;
    dribbler_.reset();
    BehaviourOutput out;
    out.intention = msg::INTENTION_MOVE;
    out.target = s.pose.position();
    out.command = motion.command(s.pose, Vec2::Zero(), kSearchTurnRate, params_.max_acceleration, s.dt);
    return out;
  }
  front_cycles_ = ballAtFront(s.ballLocal(), params_.ball_distance) ? front_cycles_ + 1 : 0;
  has_ball_ = front_cycles_ >= 2;
  if (!has_ball_) {
    dribbler_.reset();
    BehaviourOutput out = catchBall(s, navigator, motion);
    if (const int poke = pokeStrength(s)) {
      out.kick = poke;
      out.intention = msg::INTENTION_SHOOT;
      out.target = s.side.opponentGoal();
      last_kick_ns_ = s.stamp_ns;
      kicked_ = true;
    }
    return out;
  }

  const auto pass = [&](const PassTarget& t) {
    if (passing_to_ != t.robot) {
      passing_to_ = t.robot;
      pass_started_ns_ = s.stamp_ns;
    }
    const double d = (t.position - s.ball.position).norm();
    const double v0 = std::sqrt(params_.pass_arrival_speed * params_.pass_arrival_speed +
                                2.0 * params_.rolling_deceleration * d);
    const double tolerance = std::max(std::atan2(0.3, d), 0.04);
    const bool aligned =
        std::abs(core::angleDiff(s.pose.theta, headingTo(s.pose.position(), t.position))) <
        tolerance;
    return kickTowards(s, t.position, aligned, kickStrengthFor(params_, v0, params_.max_pass_strength),
                       msg::INTENTION_PASS, motion);
  };

  if (passing_to_) {
    const MateView* m = s.mate(*passing_to_);
    if (m && passable(s, *m)) {
      BehaviourOutput out = pass({m->robot, m->pose.position()});
      if (out.kick > 0) passing_to_.reset();
      return out;
    }
    passing_to_.reset();
  }
  if (context.must_pass) {
    if (const auto t = passTarget(s)) return pass(*t);
  }
  const Vec2 goal = s.side.opponentGoal();
  if ((s.ball.position - goal).norm() <= params_.shoot_range) {
    if (const auto aim = shotTarget(s)) {
      const bool aligned =
          alignedWithFreeGoal(s) &&
          std::abs(core::angleDiff(s.pose.theta, headingTo(s.pose.position(), *aim))) <
              kShotTolerance;
      return kickTowards(s, *aim, aligned, params_.shoot_strength, msg::INTENTION_SHOOT, motion);
    }
  }
  const Vec2 spot(goal.x() - s.side.sign * (params_.shoot_range - 1.5),
                  std::clamp(0.5 * s.ball.position.y(), -1.0, 1.0));
  const DribbleStep d = dribbler_.dribble(s, spot, navigator, motion);
  if (!d.planned || obstacleAhead(s) || d.arrived) {
    if (const auto t = passTarget(s)) return pass(*t);
  }
  BehaviourOutput out;
  out.command = d.command;
  out.intention = msg::INTENTION_DRIBBLE;
  out.target = spot;
  return out;
}

Vec2 supporterPosition(const Side& side, const Vec2& ball, const std::optional<Vec2>& attacker) {
  const double away = supportSide(attacker ? attacker->y() : ball.y());
  const double hx = side.field.length / 2.0 - 1.5;
  const double hy = side.field.width / 2.0 - 1.0;
  const double x = std::clamp(ball.x() + side.sign * kSupportAhead, -hx, hx);
  const double y = std::clamp(ball.y() + away * kSupportSide, -hy, hy);
  return {x, y};
}

double supportSide(double y_ref) { return y_ref > kSideDeadband ? -1.0 : 1.0; }

Vec2 defenderPosition(const Side& side, const Vec2& ball, int index, int count) {
  const Vec2 goal = side.ownGoal();
  Vec2 d = ball - goal;
  if (d.norm() < 1e-6) d = Vec2(side.sign, 0.0);
  const double dist = std::clamp(0.4 * d.norm(), kDefendMin, kDefendMax);
  const Vec2 u = d.normalized();
  const Vec2 n(-u.y(), u.x());
  const double offset = count > 1 ? (index - (count - 1) / 2.0) * 1.0 : 0.0;
  return side.clampInside(goal + u * dist + n * offset, 0.5);
}

}  // namespace omni::tactics::play

#include "tactics/play/play_params.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace omni::tactics::play {
namespace {

constexpr int kStrengthAtMaxSpeed = 128;  // field_sim's and the board's strongest step

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("PlayParams: ") + what);
}
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
bool strength(int s) { return s >= 1 && s <= 128; }

}  // namespace

Vec2 Side::clampInside(const Vec2& p, double margin) const {
  const double hx = std::max(field.length / 2.0 - margin, 0.0);
  const double hy = std::max(field.width / 2.0 - margin, 0.0);
  return {std::clamp(p.x(), -hx, hx), std::clamp(p.y(), -hy, hy)};
}

void PlayParams::validate() const {
  require(team == 0 || team == 1, "team must be 0 or 1");
  require(robot >= 1 && robot <= 8, "robot must be in 1..8");
  require(goalkeeper_id >= 0 && goalkeeper_id <= 8, "goalkeeper_id must be in 0..8");
  require(positive(field.length) && positive(field.width) && positive(field.goal_width),
          "field dimensions must be > 0");
  require(positive(max_speed) && positive(max_acceleration) &&
              positive(max_angular_acceleration) && positive(stop_deceleration) &&
              positive(stop_angular_deceleration) && positive(position_gain),
          "speeds, accelerations and gains must be > 0");
  require(positive(rotation_k1) && std::isfinite(rotation_k2) && rotation_k2 >= 0.0,
          "rotation gains: k1 > 0, k2 >= 0");
  require(positive(ball_distance) && positive(approach_distance) && positive(capture_speed) &&
              positive(dribble_speed) && positive(dribble_acceleration) &&
              positive(dribble_path_gain) && positive(shoot_range) && positive(kick_max_speed) &&
              positive(pass_arrival_speed) && positive(rolling_deceleration),
          "ball handling distances and speeds must be > 0");
  require(std::isfinite(dribble_orientation_gain) && dribble_orientation_gain >= 0.0,
          "dribble orientation gain must be >= 0");
  require(strength(shoot_strength) && strength(clear_strength) && strength(max_pass_strength),
          "kick strengths must be in 1..128");
  require(positive(set_piece_distance) && positive(drop_ball_distance) &&
              positive(set_piece_behind),
          "set piece distances must be > 0");
  require(restart_wait_ns > 0 && role_hold_ns >= 0 && mate_timeout_ns > 0 &&
              intent_period_ns >= 0,
          "times must be >= 0 (restart wait and mate timeout > 0)");
  require(std::isfinite(role_margin) && role_margin >= 0.0, "role margin must be >= 0");
}

double kickSpeed(const PlayParams& p, int strength) {
  const int s = std::clamp(strength, 0, kStrengthAtMaxSpeed);
  return p.kick_max_speed * static_cast<double>(s) / kStrengthAtMaxSpeed;
}

int kickStrengthFor(const PlayParams& p, double speed, int max_strength) {
  const double steps = std::ceil(speed / p.kick_max_speed * kStrengthAtMaxSpeed);
  if (!std::isfinite(steps)) return std::clamp(max_strength, 1, 128);
  return std::clamp(static_cast<int>(steps), 1, std::clamp(max_strength, 1, 128));
}

}  // namespace omni::tactics::play

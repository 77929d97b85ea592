#pragma once
// The arbiter's configuration: the rule parameters of the simulated human referee, and the
// keys of the arbiter section of the YAML config (all times are simulated seconds):
//
//   arbiter.field                msl|lab, msl   the field (field_sim's presets)
//   arbiter.start_delay_s        0..600, 2      first sim/truth seen -> KICKOFF(first_kickoff) FIRST_HALF
//   arbiter.first_kickoff        0..1, 0        team of the first half's kick-off (the other one starts the second)
//   arbiter.half_minutes         0.05..60, 1    length of each half (sim time from the half's first START)
//   arbiter.halves               1..2, 2        halves per match
//   arbiter.half_break_s         0..600, 2      HALF_TIME -> KICKOFF SECOND_HALF
//   arbiter.restart_delay_s      0..60, 1       STOP -> the set piece call and the ball placement
//   arbiter.setpiece_timeout_s   0.5..120, 5    set piece call -> START at the latest
//   arbiter.setpiece_grace_s     0..120, 3      set piece call -> opponents within the distance are counted
//   arbiter.setpiece_distance_m  0.5..9, 3      opponents of a set piece keep this far from the ball
//   arbiter.still_speed          0.01..2, 0.1   a robot slower than this [m/s] stands still
//   arbiter.still_s              0.1..60, 1     every robot still this long (after the call): positioned
//   arbiter.stuck_s              1..600, 8      ball moved less than stuck_distance_m in this long: drop ball
//   arbiter.stuck_distance_m     0.01..5, 0.1
//   arbiter.scrum_s              0.5..600, 3    robots of both teams at the ball this long: drop ball
//   arbiter.scrum_distance_m     0.3..2, 0.45   "at the ball": robot centre to ball centre
//   arbiter.holding_s            0.5..60, 4     the thesis' rule: holding longer than this ...
//   arbiter.holding_distance_m   0.1..20, 1     ... or moving farther than this with the ball
//   arbiter.outside_margin_m     0..2, 0.5      a robot centre this far beyond the lines is outside
//   arbiter.placement_inset_m    0..2, 0.25     throw-in and corner spots this far inside the lines
//   arbiter.drop_inset_m         0..3, 0.5      a drop ball this far inside the lines
//   arbiter.report_period_s      0.1..60, 1     arbiter/report at least this often

#include <cstdint>

#include "field_sim/field_config.hpp"
#include "frame/config.hpp"

namespace omni::arbiter {

/// Every rule parameter; times in seconds of simulated time, distances in metres.
struct ArbiterConfig {
  field_sim::FieldGeometry field = field_sim::FieldGeometry::msl();
  double start_delay_s = 2.0;
  int first_kickoff = 0;
  double half_minutes = 1.0;
  int halves = 2;
  double half_break_s = 2.0;
  double restart_delay_s = 1.0;
  double setpiece_timeout_s = 5.0;
  double setpiece_grace_s = 3.0;
  double setpiece_distance_m = 3.0;
  double still_speed = 0.1;
  double still_s = 1.0;
  double stuck_s = 8.0;
  double stuck_distance_m = 0.1;
  double scrum_s = 3.0;
  double scrum_distance_m = 0.45;
  double holding_s = 4.0;
  double holding_distance_m = 1.0;
  double outside_margin_m = 0.5;
  double placement_inset_m = 0.25;
  double drop_inset_m = 0.5;
  double report_period_s = 1.0;
};

void declareArbiterKeys(frame::ConfigSchema& schema);
/// The configuration from the validated keys.
ArbiterConfig readArbiterConfig(const frame::Config& config);

/// Seconds to int64 nanoseconds (rounded).
std::int64_t toNs(double seconds);

}  // namespace omni::arbiter

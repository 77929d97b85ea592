#include "arbiter/arbiter_config.hpp"

#include <cmath>
#include <string>

namespace omni::arbiter {

void declareArbiterKeys(frame::ConfigSchema& s) {
  const ArbiterConfig d;
  s.choice("arbiter.field", {"msl", "lab"}, "field: MSL 18 x 12 m or the 5.1 x 4.2 m lab (as field_sim.field)")
      .defaults("msl");
  s.number("arbiter.start_delay_s", "first sim/truth -> first kick-off [s sim]").range(0, 600).defaults(d.start_delay_s);
  s.integer("arbiter.first_kickoff", "team slot of the first half's kick-off").range(0, 1).defaults(d.first_kickoff);
  s.number("arbiter.half_minutes", "length of each half [min sim]").range(0.05, 60).defaults(d.half_minutes);
  s.integer("arbiter.halves", "halves per match").range(1, 2).defaults(d.halves);
  s.number("arbiter.half_break_s", "HALF_TIME -> second half kick-off [s sim]").range(0, 600).defaults(d.half_break_s);
  s.number("arbiter.restart_delay_s", "STOP -> set piece call and ball placement [s sim]")
      .range(0, 60)
      .defaults(d.restart_delay_s);
  s.number("arbiter.setpiece_timeout_s", "set piece call -> START at the latest [s sim]")
      .range(0.5, 120)
      .defaults(d.setpiece_timeout_s);
  s.number("arbiter.setpiece_grace_s", "set piece call -> opponents too close are counted [s sim]")
      .range(0, 120)
      .defaults(d.setpiece_grace_s);
  s.number("arbiter.setpiece_distance_m", "opponents of a set piece keep this far from the ball [m]")
      .range(0.5, 9)
      .defaults(d.setpiece_distance_m);
  s.number("arbiter.still_speed", "a robot slower than this stands still [m/s]").range(0.01, 2).defaults(d.still_speed);
  s.number("arbiter.still_s", "every robot still this long after a set piece call: positioned [s sim]")
      .range(0.1, 60)
      .defaults(d.still_s);
  s.number("arbiter.stuck_s", "ball within stuck_distance_m this long in play: drop ball [s sim]")
      .range(1, 600)
      .defaults(d.stuck_s);
  s.number("arbiter.stuck_distance_m", "see stuck_s [m]").range(0.01, 5).defaults(d.stuck_distance_m);
  s.number("arbiter.scrum_s", "robots of both teams at the ball this long: drop ball [s sim]")
      .range(0.5, 600)
      .defaults(d.scrum_s);
  s.number("arbiter.scrum_distance_m", "a robot centre this close to the ball centre is at the ball [m]")
      .range(0.3, 2)
      .defaults(d.scrum_distance_m);
  s.number("arbiter.holding_s", "ball holding longer than this is a violation [s sim]").range(0.5, 60).defaults(d.holding_s);
  s.number("arbiter.holding_distance_m", "moving farther than this with the ball is a violation [m]")
      .range(0.1, 20)
      .defaults(d.holding_distance_m);
  s.number("arbiter.outside_margin_m", "a robot centre this far beyond the lines is outside the field [m]")
      .range(0, 2)
      .defaults(d.outside_margin_m);
  s.number("arbiter.placement_inset_m", "throw-in and corner spots this far inside the lines [m]")
      .range(0, 2)
      .defaults(d.placement_inset_m);
  s.number("arbiter.drop_inset_m", "a drop ball this far inside the lines [m]").range(0, 3).defaults(d.drop_inset_m);
  s.number("arbiter.report_period_s", "arbiter/report at least this often [s sim]").range(0.1, 60).defaults(d.report_period_s);
}

ArbiterConfig readArbiterConfig(const frame::Config& c) {
  ArbiterConfig a;
  a.field = field_sim::FieldGeometry::preset(c.get<std::string>("arbiter.field"));
  a.start_delay_s = c.get<double>("arbiter.start_delay_s");
  a.first_kickoff = static_cast<int>(c.get<std::int64_t>("arbiter.first_kickoff"));
  a.half_minutes = c.get<double>("arbiter.half_minutes");
  a.halves = static_cast<int>(c.get<std::int64_t>("arbiter.halves"));
  a.half_break_s = c.get<double>("arbiter.half_break_s");
  a.restart_delay_s = c.get<double>("arbiter.restart_delay_s");
  a.setpiece_timeout_s = c.get<double>("arbiter.setpiece_timeout_s");
  a.setpiece_grace_s = c.get<double>("arbiter.setpiece_grace_s");
  a.setpiece_distance_m = c.get<double>("arbiter.setpiece_distance_m");
  a.still_speed = c.get<double>("arbiter.still_speed");
  a.still_s = c.get<double>("arbiter.still_s");
  a.stuck_s = c.get<double>("arbiter.stuck_s");
  a.stuck_distance_m = c.get<double>("arbiter.stuck_distance_m");
  a.scrum_s = c.get<double>("arbiter.scrum_s");
  a.scrum_distance_m = c.get<double>("arbiter.scrum_distance_m");
  a.holding_s = c.get<double>("arbiter.holding_s");
  a.holding_distance_m = c.get<double>("arbiter.holding_distance_m");
  a.outside_margin_m = c.get<double>("arbiter.outside_margin_m");
  a.placement_inset_m = c.get<double>("arbiter.placement_inset_m");
  a.drop_inset_m = c.get<double>("arbiter.drop_inset_m");
  a.report_period_s = c.get<double>("arbiter.report_period_s");
  return a;
}

std::int64_t toNs(double seconds) { return static_cast<std::int64_t>(std::llround(seconds * 1e9)); }

}  // namespace omni::arbiter

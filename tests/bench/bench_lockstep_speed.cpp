// Lockstep speed of whole simulations as real processes: field_sim plus N robot stacks (six
// processes each), every robot driving its own circle; prints simulated seconds per wall second
// and the wall time per tick (median, p99) for 1 robot and for 3 v 3.
//   bench_lockstep_speed [SIM_SECONDS]      (OMNI_DOMAIN_OFFSET selects the domain block, default 152)

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

#include "dds/domains.hpp"
#include "dds/typed.hpp"
#include "eval/path_metrics.hpp"
#include "msg/simPubSubTypes.h"
#include "stack_launcher.hpp"

namespace omni {
namespace {

using Clock = std::chrono::steady_clock;

void measure(const char* label, int per_team, int teams, int offset, double seconds) {
  tools::LaunchOptions o;
  o.bin_dir = tools::executableDir().parent_path() / "bin";
  o.domain_offset = offset;
  o.log_dir = tools::executableDir() / "lockstep-logs";
  for (int team = 0; team < teams; ++team) {
    for (int id = 1; id <= per_team; ++id) {
      tools::SimRobot r;
      r.team = team;
      r.robot = id;
      // The 1 m circle around (cx, 0) starts at (cx + 1, 0).
      const double cx = (team == 0 ? -1.0 : 1.0) * (2.0 + 3.0 * (id - 1));
      r.start = {cx + 1.0, 0.0, 0.0};
      r.overrides = {"tactics.path=circle"};
      o.robots.push_back(r);
    }
  }
  o.field_overrides = {"field_sim.field=msl"};
  dds::Participant field(dds::fieldDomain(offset));
  dds::Reader<msg::SimTruth, msg::SimTruthPubSubType> truth(field, dds::TopicId::SimTruth);
  tools::StackLauncher stack(o);
  std::optional<Clock::time_point> first, last;
  std::vector<double> tick_ms;
  double sim = 0.0, sim_first = 0.0;
  const auto give_up = Clock::now() + std::chrono::seconds(300);
  while (sim < seconds && Clock::now() < give_up) {
    if (!truth.waitForData(std::chrono::milliseconds(200))) continue;
    for (const msg::SimTruth& t : truth.takeAll()) {
      if (t.tick() == 0) continue;
      const auto now = Clock::now();
      sim = static_cast<double>(t.sim_time_ns()) * 1e-9;
      if (!first) { first = now; sim_first = sim; }
      if (last) tick_ms.push_back(std::chrono::duration<double, std::milli>(now - *last).count());
      last = now;
    }
  }
  const double wall = first && last ? std::chrono::duration<double>(*last - *first).count() : 0.0;
  const eval::Percentiles p = eval::percentiles(tick_ms);
  std::printf("%-10s %2d robots: %6.1f simulated s per wall s; tick wall time median %.2f ms, p99 %.2f ms\n",
              label, per_team * teams, wall > 0 ? (sim - sim_first) / wall : 0.0, p.median, p.p99);
}

int run(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 30.0;
  const char* env = std::getenv(dds::kDomainOffsetEnv);
  const int offset = env ? dds::parseDomainOffset(env) : 152;
  measure("1 robot", 1, 1, offset, seconds);
  measure("3 v 3", 3, 2, offset, seconds);
  return 0;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) { return omni::run(argc, argv); }

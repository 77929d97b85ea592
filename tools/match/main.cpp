// omni-match: a simulated match as real processes. Launches field_sim (both teams), the arbiter,
// omni-refbox --auto, the two referee_bridges and every robot's stack in play mode; prints
// progress on stderr and, at the end, one JSON line with the result (MatchStats::result()).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

#include "dds/domains.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "domain_lock.hpp"
#include "match_launcher.hpp"
#include "match_plan.hpp"
#include "match_stats.hpp"
#include "msg/matchPubSubTypes.h"
#include "msg/simPubSubTypes.h"

namespace omni {
namespace {

using WallClock = std::chrono::steady_clock;
constexpr double kStallS = 120.0;  // no sim/truth for this long: the simulation is stuck

struct MatchArgs {
  std::string size = "3v3";
  double minutes = 2.0;
  int seed = 1;
  bool realtime = false, json = false, domain_locked = false;
  int offset = -1;
  double wall_limit_s = 0.0;
  double progress_s = 3.0;
  std::string log_dir = "build/match-logs";
  std::vector<std::string> robot_sets, field_sets, arbiter_sets;
};

int runMatch(const MatchArgs& a) {
  tools::MatchPlanOptions plan;
  plan.size = tools::parseMatchSize(a.size);
  plan.seed = a.seed;
  plan.realtime = a.realtime;
  plan.robot_sets = a.robot_sets;
  plan.field_sets = a.field_sets;
  tools::MatchSetup setup;
  setup.launch = tools::matchLaunchOptions(plan);
  setup.launch.bin_dir = tools::executableDir();
  setup.launch.domain_offset = a.offset >= 0 ? a.offset : dds::domainOffsetFromEnvironment();
  setup.launch.log_dir = a.log_dir;
  setup.half_minutes = a.minutes / 2.0;
  setup.arbiter_sets = a.arbiter_sets;
  setup.refbox_port = tools::refboxPortFor(setup.launch.domain_offset);
  const double match_s = a.minutes * 60.0;
  // The arbiter ends the match; these guards end a match that never ends (a stalled process).
  const double sim_limit_s = match_s + 120.0;
  const double wall_limit_s = a.wall_limit_s > 0 ? a.wall_limit_s : 300.0 + 20.0 * match_s;

  std::optional<tools::DomainLock> domains;
  if (!a.domain_locked) domains.emplace(setup.launch.domain_offset);  // throws when taken: exit 2
  dds::ShutdownSignal shutdown;
  dds::Participant field(dds::fieldDomain(setup.launch.domain_offset));
  dds::Reader<msg::SimTruth, msg::SimTruthPubSubType> truth(field, dds::TopicId::SimTruth);
  dds::Reader<msg::MatchReport, msg::MatchReportPubSubType> report(field, dds::TopicId::MatchReport);

  const auto wall_start = WallClock::now();
  const auto wall = [&] { return std::chrono::duration<double>(WallClock::now() - wall_start).count(); };
  tools::MatchStats stats;
  std::string error;
  tools::MatchLauncher launcher(setup);
  try {
    launcher.startAll();
  } catch (const std::exception& e) {
    error = std::string("launch failed: ") + e.what();
  }
  double next_progress = a.progress_s, last_truth = wall();
  while (error.empty()) {
    if (shutdown.requested()) { error = "interrupted"; break; }
    if (truth.waitForData(std::chrono::milliseconds(200))) {
      for (const msg::SimTruth& t : truth.takeAll()) stats.addTruth(t, wall());
      last_truth = wall();
    }
    for (const msg::MatchReport& r : report.takeAll()) stats.setReport(r);
    if (stats.finished()) break;
    if (const auto dead = launcher.exited(); !dead.empty()) {
      error = "process exited: " + dead.front() + " (see " + launcher.group().logOf(dead.front()).string() + ")";
    } else if (stats.simSeconds() > sim_limit_s) {
      error = "the arbiter did not finish the match within " + std::to_string(sim_limit_s) + " simulated s";
    } else if (wall() - last_truth > kStallS) {
      error = "no simulation tick for " + std::to_string(kStallS) + " wall s (see the logs in " + a.log_dir + ")";
    } else if (wall() > wall_limit_s) {
      error = "wall-time guard: " + std::to_string(wall_limit_s) + " s passed";
    }
    if (wall() >= next_progress) {
      std::cerr << "omni-match: " << stats.progressLine() << std::endl;
      next_progress = wall() + a.progress_s;
    }
  }
  const double wall_end = wall();
  const tools::StopReport stopped = launcher.stop(std::chrono::seconds(10));

  nlohmann::ordered_json out;
  out["tool"] = "omni-match";
  out["size"] = tools::toString(plan.size);
  out["minutes"] = a.minutes;
  out["seed"] = a.seed;
  out["realtime"] = a.realtime;
  const nlohmann::ordered_json result = stats.result();
  for (const auto& [key, value] : result.items()) out[key] = value;
  out["wall_seconds"] = wall_end;
  out["processes"] = stopped.stopped + stopped.killed.size() + stopped.failed.size();
  out["stop"] = {{"clean", stopped.clean()}, {"killed", stopped.killed}, {"failed", stopped.failed}};
  if (std::ifstream in(launcher.refboxStatsPath()); in) {
    const auto box = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!box.is_discarded()) out["refbox"] = box;
  }
  out["log_dir"] = a.log_dir;
  if (!error.empty()) out["error"] = error;
  std::cout << out.dump() << std::endl;
  return error.empty() ? 0 : 1;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  CLI::App app{"omni-match: a simulated match (field_sim, arbiter, omni-refbox, two referee_bridges, "
               "2 x N robot stacks) as real processes; prints one JSON line with the result"};
  omni::MatchArgs a;
  app.add_option("--size", a.size, "robots per team: 1v0 | 1v1 | 3v3 | 5v5 (any NvM, N 1..5, M 0..5)")
      ->capture_default_str();
  app.add_option("--minutes", a.minutes, "simulated match length (two halves of M/2) [min]")
      ->check(CLI::Range(0.1, 120.0))->capture_default_str();
  app.add_option("--seed", a.seed, "simulation seed")->check(CLI::Range(0, 2147483647))->capture_default_str();
  app.add_flag("--realtime", a.realtime,
               "every process in realtime mode instead of lockstep: robot_server's 50 Hz loops pace "
               "field_sim at 1.0x, every process keeps its own clock");
  app.add_flag("--json", a.json, "print the result as one JSON line (the only output format)");
  app.add_option("--log-dir", a.log_dir, "every process's stderr goes to <name>.log here")->capture_default_str();
  app.add_option("--offset", a.offset, "DDS domain offset (default: OMNI_DOMAIN_OFFSET or 0); "
                                       "the RefBox port is 28097 + offset");
  app.add_flag("--domain-locked", a.domain_locked,
               "the caller holds the lock of the --offset domains (/tmp/omni-dds-slot-N.lock), as the tests do; "
               "otherwise omni-match takes it and refuses an offset in use");
  app.add_option("--wall-limit", a.wall_limit_s, "give up after this many wall seconds (default 300 + 20 x match seconds)");
  app.add_option("--progress", a.progress_s, "wall seconds between progress lines on stderr")
      ->check(CLI::Range(0.1, 3600.0))->capture_default_str();
  app.add_option("--set", a.robot_sets, "KEY=VALUE for every robot process (repeatable)");
  app.add_option("--field-set", a.field_sets, "KEY=VALUE for field_sim (repeatable)");
  app.add_option("--arbiter-set", a.arbiter_sets, "KEY=VALUE for the arbiter (repeatable)");
  // A launcher script gives defaults first; a later occurrence of an option wins.
  for (const char* name : {"--size", "--minutes", "--seed", "--log-dir", "--offset", "--wall-limit", "--progress"}) {
    app.get_option(name)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  }
  CLI11_PARSE(app, argc, argv);
  try {
    return omni::runMatch(a);
  } catch (const std::exception& e) {
    std::cerr << "omni-match: " << e.what() << '\n';
    return 2;
  }
}

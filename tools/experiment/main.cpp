// omni-experiment: the thesis' experiments through the real chain. `path-following` runs
// field_sim and one robot stack in lockstep (real processes, the emulated board on a pty) and
// prints one JSON line of metrics computed from the simulator's ground truth.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/paths/path_factory.hpp"
#include "core/paths/waypoints_csv.hpp"
#include "dds/domains.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "eval/path_metrics.hpp"
#include "msg/simPubSubTypes.h"
#include "path_scorer.hpp"
#include "stack_launcher.hpp"

namespace omni {
namespace {

using WallClock = std::chrono::steady_clock;

std::shared_ptr<const core::Path> loadPath(const std::string& spec) {
  if (spec.size() > 4 && spec.substr(spec.size() - 4) == ".csv") {
    std::ifstream in(spec);
    if (!in) throw std::runtime_error("cannot open path file '" + spec + "'");
    std::stringstream text;
    text << in.rdbuf();
    return core::makePolylineFromCsv(text.str());
  }
  return core::makeNamedPath(spec);
}

struct PathFollowingArgs {
  std::string controller = "op", orientation = "constant", path = "eight", trace;
  double speed = 1.0, seconds = 60.0;
  int seed = 1;
  int offset = -1;
  bool json = false, progress = false;
  std::string log_dir = "build/experiment-logs";
  std::string plant = "dynamic";
  std::vector<std::string> robot_sets, field_sets;
};

int runPathFollowing(const PathFollowingArgs& a) {
  auto path = loadPath(a.path);
  const core::PathPoint start = path->at(0.0);
  const int offset = a.offset >= 0 ? a.offset : dds::domainOffsetFromEnvironment();

  tools::LaunchOptions launch;
  launch.bin_dir = tools::executableDir();
  launch.domain_offset = offset;
  launch.log_dir = a.log_dir;
  tools::SimRobot robot;
  robot.start = {start.position.x(), start.position.y(), 0.0};
  robot.overrides = {"tactics.path=" + (a.path.ends_with(".csv") ? std::string("file") : a.path),
                     "tactics.controller=" + a.controller, "tactics.orientation=" + a.orientation,
                     "tactics.speed=" + std::to_string(a.speed)};
  // The NMPC's solve statistics come back through a file tactics writes at exit.
  const bool nmpc = a.controller.starts_with("nmpc-");
  const std::filesystem::path stats_file =
      std::filesystem::absolute(a.log_dir) / ("nmpc_stats_" + std::to_string(offset) + ".json");
  if (nmpc) {
    std::filesystem::create_directories(a.log_dir);
    std::filesystem::remove(stats_file);
    robot.overrides.push_back("tactics.nmpc_stats_file=" + stats_file.string());
  }
  if (a.path.ends_with(".csv")) robot.overrides.push_back("tactics.path_file=" + a.path);
  robot.overrides.insert(robot.overrides.end(), a.robot_sets.begin(), a.robot_sets.end());
  launch.robots = {robot};
  // The lab of the thesis; the ball waits in a corner, away from the path.
  launch.field_overrides = {"field_sim.field=lab", "field_sim.seed=" + std::to_string(a.seed),
                            "field_sim.plant=" + a.plant, "field_sim.ball=[2.2,1.9]"};
  launch.field_overrides.insert(launch.field_overrides.end(), a.field_sets.begin(), a.field_sets.end());

  dds::ShutdownSignal shutdown;
  dds::Participant field(dds::fieldDomain(offset));
  dds::Reader<msg::SimTruth, msg::SimTruthPubSubType> truth(field, dds::TopicId::SimTruth);
  tools::PathScorer scorer(path, a.orientation == "dynamic", a.speed);
  std::ofstream trace;
  if (!a.trace.empty()) {
    trace.open(a.trace);
    if (!trace) throw std::runtime_error("cannot write trace file '" + a.trace + "'");
    trace << "t,x,y,theta,distance_error,orientation_error,q1,q2,q3,saturated\n";
  }

  const auto wall_start = WallClock::now();
  tools::StackLauncher stack(launch);
  std::vector<double> cycle_ms;
  std::optional<WallClock::time_point> last_tick;
  std::uint64_t timeouts = 0;
  double sim_time = 0.0, first_tick_wall = 0.0;
  std::string failure;
  auto idle_since = WallClock::now();
  while (!shutdown.requested() && sim_time < a.seconds) {
    if (!truth.waitForData(std::chrono::milliseconds(200))) {
      const auto dead = stack.exited();
      if (!dead.empty()) { failure = "process exited: " + dead.front(); break; }
      if (WallClock::now() - idle_since > std::chrono::seconds(60)) {
        failure = "no simulation tick for 60 s (see the logs in " + a.log_dir + ")";
        break;
      }
      continue;
    }
    idle_since = WallClock::now();
    for (const msg::SimTruth& t : truth.takeAll()) {
      if (t.robots().empty() || t.tick() == 0) continue;
      const auto now = WallClock::now();
      if (last_tick) cycle_ms.push_back(std::chrono::duration<double, std::milli>(now - *last_tick).count());
      else first_tick_wall = std::chrono::duration<double>(now - wall_start).count();
      last_tick = now;
      sim_time = static_cast<double>(t.sim_time_ns()) * 1e-9;
      timeouts = t.lockstep_timeouts();
      const msg::RobotTruth& r = t.robots()[0];
      const Eigen::Vector3d actual(r.wheel_actual()[0], r.wheel_actual()[1], r.wheel_actual()[2]);
      const Eigen::Vector3d cmd(r.wheel_commanded()[0], r.wheel_commanded()[1], r.wheel_commanded()[2]);
      const tools::ScoredTick s =
          scorer.add(sim_time, {r.pose().x(), r.pose().y(), r.pose().theta()}, actual, cmd);
      if (trace) {
        trace << s.time << ',' << s.pose.x << ',' << s.pose.y << ',' << s.pose.theta << ','
              << s.distance_error << ',' << s.orientation_error << ',' << actual(0) << ','
              << actual(1) << ',' << actual(2) << ',' << (s.saturated ? 1 : 0) << '\n';
      }
      if (a.progress && t.tick() % 500 == 0) {
        std::cerr << "\rsimulated " << sim_time << " s of " << a.seconds << " s" << std::flush;
      }
    }
  }
  if (a.progress) std::cerr << '\n';
  const double wall = std::chrono::duration<double>(WallClock::now() - wall_start).count();
  // Stop the stack now (tactics writes its NMPC statistics on a clean exit).
  if (nmpc) stack.group().stopAll(std::chrono::seconds(5));

  nlohmann::ordered_json out;
  out["tool"] = "omni-experiment";
  out["experiment"] = "path-following";
  out["controller"] = a.controller;
  out["orientation"] = a.orientation;
  out["path"] = a.path;
  out["speed_mps"] = a.speed;
  out["seed"] = a.seed;
  out["plant"] = a.plant;
  out["seconds"] = sim_time;
  for (const auto& [key, value] : scorer.metrics().summary()) out[key] = value;
  const eval::Percentiles c = eval::percentiles(cycle_ms);
  out["cycle_ms_mean"] = c.mean;
  out["cycle_ms_median"] = c.median;
  out["cycle_ms_p99"] = c.p99;
  out["cycle_ms_max"] = c.max;
  out["lockstep_timeouts"] = timeouts;
  // NMPC solve times [ms] and solves that fell back to the ch. 4 controller; null for the
  // ch. 4 controllers, which solve nothing (their per-cycle cost is in cycle_ms_*).
  out["solve_ms_median"] = nullptr;
  out["solve_ms_p99"] = nullptr;
  out["solve_ms_max"] = nullptr;
  out["fallbacks"] = nullptr;
  if (nmpc) {
    std::ifstream in(stats_file);
    nlohmann::json stats;
    if (in && (in >> stats) && stats.is_object()) {
      for (const char* key : {"solve_ms_median", "solve_ms_p99", "solve_ms_max", "fallbacks"}) {
        out[key] = stats.value(key, nlohmann::json());
      }
      out["nmpc_solves"] = stats.value("solves", nlohmann::json());
      out["nmpc_timeouts"] = stats.value("timeouts", nlohmann::json());
      out["nmpc_failures"] = stats.value("failures", nlohmann::json());
      out["nmpc_skipped"] = stats.value("skipped", nlohmann::json());
    } else if (failure.empty()) {
      failure = "no NMPC statistics from tactics (" + stats_file.string() + ")";
    }
  }
  out["startup_s"] = first_tick_wall;
  out["sim_speed"] = wall - first_tick_wall > 0 ? sim_time / (wall - first_tick_wall) : 0.0;
  // A robot that never drove has "followed" nothing: its errors are those of standing at the
  // start (every command late or missing), which must not pass for a result.
  if (failure.empty() && sim_time > 1.0 && scorer.metrics().maxWheelSpeed() == 0.0) {
    failure = "the robot never drove (no drive command reached the wheels; see the logs in " +
              a.log_dir + ")";
  }
  if (!failure.empty()) out["error"] = failure;
  std::cout << out.dump() << std::endl;
  return failure.empty() ? 0 : 1;
}

}  // namespace
}  // namespace omni

int main(int argc, char** argv) {
  CLI::App app{"omni-experiment: the thesis' experiments through the real process chain"};
  app.require_subcommand(1);
  omni::PathFollowingArgs pf;
  CLI::App* sub = app.add_subcommand(
      "path-following", "thesis ch. 4.4: field_sim + one robot stack in lockstep; one JSON line");
  sub->add_option("--controller", pf.controller, "op | vv (ch. 4) | nmpc-op | nmpc-vv (ch. 5)")
      ->check(CLI::IsMember({"op", "vv", "nmpc-op", "nmpc-vv"}))->capture_default_str();
  sub->add_option("--orientation", pf.orientation, "constant | dynamic (4.29)")
      ->check(CLI::IsMember({"constant", "dynamic"}))->capture_default_str();
  sub->add_option("--path", pf.path, "eight | eight-dribbling | sinusoid | circle | line | FILE.csv")->capture_default_str();
  sub->add_option("--speed", pf.speed, "desired speed v_d [m/s]")->check(CLI::Range(0.1, 3.0))->capture_default_str();
  sub->add_option("--seed", pf.seed, "simulation seed")->capture_default_str();
  sub->add_option("--seconds", pf.seconds, "simulated duration [s]")->check(CLI::Range(0.1, 3600.0))->capture_default_str();
  sub->add_option("--plant", pf.plant, "dynamic | identified")->check(CLI::IsMember({"dynamic", "identified"}))->capture_default_str();
  sub->add_option("--offset", pf.offset, "DDS domain offset (default: OMNI_DOMAIN_OFFSET or 0)");
  sub->add_option("--trace", pf.trace, "also write the per-tick ground truth to this CSV");
  sub->add_option("--log-dir", pf.log_dir, "the processes' stderr logs")->capture_default_str();
  sub->add_option("--set", pf.robot_sets, "KEY=VALUE for every robot process (repeatable)");
  sub->add_option("--field-set", pf.field_sets, "KEY=VALUE for field_sim (repeatable)");
  sub->add_flag("--json", pf.json, "print the result as one JSON line (the only output format)");
  sub->add_flag("--progress", pf.progress, "show simulated time on stderr while running");
  CLI11_PARSE(app, argc, argv);
  try {
    return omni::runPathFollowing(pf);
  } catch (const std::exception& e) {
    std::cerr << "omni-experiment: " << e.what() << '\n';
    return 1;
  }
}

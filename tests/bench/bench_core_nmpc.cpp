// NMPC solve times (printed, not asserted). States come from the eight-path closed loop on
// core's actuator model (3.19–3.21) and wheel saturation, driven by the N = 3 NMPC follower;
// every configuration then re-solves the same states in order (warm starts shifted by one
// 20 ms cycle, as in the stack). Counters per configuration: solve-time median, p90, p99 and
// max [ms], mean Ipopt iterations, failed and timed-out solves, and the ratios of median and
// p99 to the 20 ms cycle and of the mean to the thesis' averages (35 ms, fig. 5.4, to 108 ms,
// fig. 5.7; 2 GHz Pentium M, donlp2). The solver's CPU cap is raised to 0.5 s here so that
// slow configurations are measured, not cut.
//
// getrusage: the process links fast_getrusage.cpp (a vDSO-clock getrusage); every
// configuration runs with it except "/libc-getrusage", the libc system call the tactics
// process keeps: the pair measures what Ipopt 3.11's own timers cost.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/actuator.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/nmpc_follower.hpp"
#include "core/nmpc/exact_discretization.hpp"
#include "core/paths/eight_path.hpp"
#include "fast_getrusage.hpp"

namespace {

using namespace omni::core;

constexpr double kCycle = 0.02;
constexpr int kRecordedCycles = 750;  // 15 s, about 1.5 laps of the eight

struct Recorded {
  Pose2 state;
  double reference;
};

std::shared_ptr<const Path> eightPath() {
  static const std::shared_ptr<const Path> path =
      std::make_shared<EightPath>(EightPath::pathFollowing());
  return path;
}

NmpcParams thesis(bool vv, bool dynamic) {
  NmpcParams p = vv ? NmpcParams::thesisVirtualVehicle() : NmpcParams::thesisOrthogonalProjection();
  p.orientation = dynamic ? OrientationMode::kCurvature : OrientationMode::kConstant;
  p.delay = 2 * kCycle;
  return p;
}

// The closed loop whose solved states every configuration replays.
const std::vector<Recorded>& recorded(bool vv, bool dynamic) {
  static std::vector<Recorded> cache[2][2];
  std::vector<Recorded>& out = cache[vv][dynamic];
  if (!out.empty()) return out;
  omni::bench::enableFastGetrusage(true);
  const RobotGeometry g = RobotGeometry::fieldPlayer();
  PathFollowerParams fb;
  fb.method = vv ? TranslationMethod::kVirtualVehicle : TranslationMethod::kOrthogonalProjection;
  fb.orientation = dynamic ? OrientationMode::kCurvature : OrientationMode::kConstant;
  fb.rotation.k2 = 0.2;
  Pose2 pose{0.0, 0.05, 0.0};
  NmpcFollower follower(eightPath(), pose, thesis(vv, dynamic), fb);
  ActuatorModel actuator(g, kCycle);
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  for (int k = 0; k < kRecordedCycles; ++k) {
    const NmpcFollowerOutput o = follower.step(pose, velocity.z(), kCycle);
    out.push_back({o.solved_state, o.solved_reference});
    velocity = actuator.stepRobot(o.command);
    pose = exactPoseStep(pose, velocity, kCycle);
  }
  return out;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void replay(benchmark::State& state, bool vv, bool dynamic, int horizon, bool warm, bool exact,
            bool fast_clock) {
  const std::vector<Recorded>& states = recorded(vv, dynamic);
  NmpcParams p = thesis(vv, dynamic);
  p.horizon_steps = p.control_steps = horizon;
  p.tau = 0.6 / horizon;  // the thesis' prediction horizon T_p = 0.6 s, finer steps
  p.warm_start = warm;
  p.hessian = exact ? NmpcHessian::kExact : NmpcHessian::kLimitedMemory;
  p.max_cpu_time = 0.5;
  p.max_iterations = 200;
  omni::bench::enableFastGetrusage(fast_clock);
  // Long horizons replay every third state so one configuration stays within seconds.
  const std::size_t stride = horizon >= 20 ? 3 : 1;
  std::vector<double> ms;
  double iterations = 0.0;
  int failed = 0;
  int timed_out = 0;
  for (auto _ : state) {
    NmpcController controller(p, eightPath());
    for (std::size_t i = 0; i < states.size(); i += stride) {
      const NmpcResult r = controller.solve(states[i].state, states[i].reference);
      ms.push_back(1e3 * r.solve_time);
      iterations += r.iterations;
      failed += r.status == NmpcStatus::kFailed;
      timed_out += r.status == NmpcStatus::kTimeOut;
      controller.shiftWarmStart(kCycle * static_cast<double>(stride));
    }
  }
  omni::bench::enableFastGetrusage(true);
  const double mean = [&] {
    double s = 0.0;
    for (double x : ms) s += x;
    return s / static_cast<double>(ms.size());
  }();
  const double median = quantile(ms, 0.5);
  const double p99 = quantile(ms, 0.99);
  state.counters["solves"] = static_cast<double>(ms.size());
  state.counters["median_ms"] = median;
  state.counters["p90_ms"] = quantile(ms, 0.9);
  state.counters["p99_ms"] = p99;
  state.counters["max_ms"] = *std::max_element(ms.begin(), ms.end());
  state.counters["mean_ms"] = mean;
  state.counters["iter"] = iterations / static_cast<double>(ms.size());
  state.counters["failed"] = failed;
  state.counters["timeouts"] = timed_out;
  state.counters["med/cycle"] = median / 20.0;
  state.counters["p99/cycle"] = p99 / 20.0;
  state.counters["mean/35ms"] = mean / 35.0;
  state.counters["mean/108ms"] = mean / 108.0;
}

void registerAll() {
  struct Config {
    int horizon;
    bool warm;
    bool exact;
    bool fast_clock;
  };
  const Config configs[] = {{3, true, true, true},   {3, true, true, false},
                            {3, false, true, true},  {3, true, false, true},
                            {3, false, false, true}, {10, true, true, true},
                            {10, false, true, true}, {10, true, false, true},
                            {20, true, true, true},  {20, true, false, true}};
  for (bool vv : {false, true}) {
    for (const Config& c : configs) {
      std::string name = std::string("NMPC/") + (vv ? "vv" : "op") + "/N" +
                         std::to_string(c.horizon) + (c.warm ? "/warm" : "/cold") +
                         (c.exact ? "/exact" : "/lbfgs") + (c.fast_clock ? "" : "/libc-getrusage");
      benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) {
        replay(s, vv, false, c.horizon, c.warm, c.exact, c.fast_clock);
      })->Iterations(1)->Unit(benchmark::kMillisecond);
    }
    std::string name = std::string("NMPC/") + (vv ? "vv" : "op") + "/N3/warm/exact/dynamic-orientation";
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& s) {
      replay(s, vv, true, 3, true, true, true);
    })->Iterations(1)->Unit(benchmark::kMillisecond);
  }
}

const bool kRegistered = (registerAll(), true);

}  // namespace

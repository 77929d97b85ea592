// omni-sim-demo: one robot follows a path in closed loop (kinematic model, identified actuator
// dynamics, wheel saturation) and prints one JSON line of ground-truth metrics.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "closed_loop_sim.hpp"
#include "core/paths/path_factory.hpp"
#include "core/paths/waypoints_csv.hpp"

namespace {

using namespace omni;

std::shared_ptr<const core::Path> loadPath(const std::string& spec) {
  if (spec.size() > 4 && spec.substr(spec.size() - 4) == ".csv") {
    std::ifstream in(spec);
    if (!in) throw std::runtime_error("cannot open path file '" + spec + "'");
    std::stringstream text;
    text << in.rdbuf();
    try {
      return core::makePolylineFromCsv(text.str());
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(spec + ": " + e.what());
    }
  }
  return core::makeNamedPath(spec);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"omni-sim-demo: closed-loop path following of one robot (thesis ch. 4) without "
               "middleware; prints one JSON line of metrics"};
  std::string controller = "op", orientation = "constant", path_spec = "eight", trace_file;
  double seconds = 30.0, speed = 1.0;
  bool goalkeeper = false;
  app.add_option("--controller", controller, "op (orthogonal projection) or vv (Virtual Vehicle)")
      ->check(CLI::IsMember({"op", "vv"}))->capture_default_str();
  app.add_option("--orientation", orientation,
                 "constant (theta_d = 0) or dynamic (theta_d = theta_P + 0.9 c v_d^2, eq. 4.29)")
      ->check(CLI::IsMember({"constant", "dynamic"}))->capture_default_str();
  app.add_option("--path", path_spec,
                 "eight | eight-dribbling | sinusoid | circle | line | FILE.csv (x,y waypoints)")
      ->capture_default_str();
  app.add_option("--seconds", seconds, "simulated duration [s]")
      ->check(CLI::Range(0.02, 3600.0))->capture_default_str();
  app.add_option("--speed", speed, "desired translation speed v_d [m/s]")
      ->check(CLI::Range(0.0, 3.0))->capture_default_str();
  app.add_flag("--goalkeeper", goalkeeper, "use the goalkeeper's wheel distance (0.21 m)");
  app.add_option("--trace", trace_file, "also write the per-cycle trace to this CSV file");
  CLI11_PARSE(app, argc, argv);

  try {
    auto path = loadPath(path_spec);
    tools::ClosedLoopConfig cfg;
    auto& f = cfg.follower;
    f.method = controller == "op" ? core::TranslationMethod::kOrthogonalProjection
                                  : core::TranslationMethod::kVirtualVehicle;
    f.orthogonal_projection.desired_speed = speed;
    f.virtual_vehicle.desired_speed = speed;
    f.orientation = orientation == "constant" ? core::OrientationMode::kConstant
                                              : core::OrientationMode::kCurvature;
    const core::PathPoint start = path->at(0.0);
    cfg.start = {start.position.x(), start.position.y(), 0.0};
    const auto geometry =
        goalkeeper ? core::RobotGeometry::goalkeeper() : core::RobotGeometry::fieldPlayer();
    tools::ClosedLoopSim sim(path, geometry, cfg);

    std::ofstream trace;
    if (!trace_file.empty()) {
      trace.open(trace_file);
      if (!trace) throw std::runtime_error("cannot write trace file '" + trace_file + "'");
      trace << "t,x,y,theta,distance_error,orientation_error,q1,q2,q3,saturated,s_dot\n";
    }
    const int cycles = static_cast<int>(std::lround(seconds / cfg.control_period));
    for (int i = 0; i < cycles; ++i) {
      const tools::CycleRecord r = sim.step();
      if (trace) {
        trace << r.time << ',' << r.pose.x << ',' << r.pose.y << ',' << r.pose.theta << ','
              << r.distance_error << ',' << r.orientation_error << ',' << r.actual_wheels(0)
              << ',' << r.actual_wheels(1) << ',' << r.actual_wheels(2) << ','
              << (r.saturated ? 1 : 0) << ',' << r.s_dot << '\n';
      }
    }

    nlohmann::ordered_json out;
    out["tool"] = "omni-sim-demo";
    out["controller"] = controller;
    out["orientation"] = orientation;
    out["path"] = path_spec;
    out["speed_mps"] = speed;
    out["seconds"] = sim.time();
    out["cycles"] = cycles;
    for (const auto& [key, value] : sim.metrics().summary()) out[key] = value;
    std::cout << out.dump() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "omni-sim-demo: " << e.what() << '\n';
    return 1;
  }
}

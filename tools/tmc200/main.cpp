// omni-tmc200: bench tool for a TMC200 motor board, real (/dev/ttyUSB0) or emulated
// (omni-tmc200-emulator prints its pty path). Every command initialises the board first and
// stops the motors (SV 0 0 0) when it ends. Output is JSON, one object per line.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench.hpp"
#include "tmc200/kicker.hpp"

namespace {

using namespace omni;
using omni::tools::tmc200::BenchSession;

Eigen::Vector3d toVector(const std::vector<double>& v) { return Eigen::Vector3d(v.at(0), v.at(1), v.at(2)); }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"omni-tmc200: bench tool for a TMC200 motor board (real or emulated); prints JSON lines"};
  std::string port;
  int send_level = 3, mode = 2;
  double rate = 50.0, init_timeout_s = 5.0;
  app.add_option("--port", port, "serial device, e.g. /dev/ttyUSB0 or the emulator's pty")->required();
  app.add_option("--send-level", send_level, "SSEND level 0..5")->check(CLI::Range(0, 5))->capture_default_str();
  app.add_option("--mode", mode, "SMODE of PID velocity control (inferred numbering)")
      ->check(CLI::Range(0, 9))->capture_default_str();
  app.add_option("--rate", rate, "cycles per second")->check(CLI::Range(1.0, 200.0))->capture_default_str();
  app.add_option("--init-timeout", init_timeout_s, "seconds to wait for the board")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  app.require_subcommand(1);

  auto* init = app.add_subcommand("init", "initialise the board and report the status");
  auto* status = app.add_subcommand("status", "initialise, run a few cycles at rest, report battery, temperatures, flags");
  std::vector<double> set_speeds;
  double set_seconds = 1.0;
  auto* set = app.add_subcommand("set", "drive the wheels at V1 V2 V3 [m/s] for a while, then stop");
  set->add_option("speeds", set_speeds, "wheel speeds V1 V2 V3 [m/s]")->required()->expected(3);
  set->add_option("--for", set_seconds, "seconds")->check(CLI::Range(0.02, 3600.0))->capture_default_str();
  int strength = 0;
  auto* kick = app.add_subcommand("kick", "fire the kicker once");
  kick->add_option("strength", strength, "1..128")->required()->check(CLI::Range(1, omni::hw::tmc200::kKickStrengths));
  double log_seconds = 0.0;
  std::vector<double> log_speeds{0.0, 0.0, 0.0};
  auto* log = app.add_subcommand("log", "print every feedback line as JSON for SECONDS");
  log->add_option("seconds", log_seconds, "duration [s]")->required()->check(CLI::Range(0.02, 86400.0));
  log->add_option("--speeds", log_speeds, "wheel speeds V1 V2 V3 [m/s] while logging")->expected(3)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    hw::tmc200::DriverConfig cfg;
    cfg.send_level = send_level;
    cfg.control_mode = mode;
    BenchSession session(port, cfg, rate);
    const std::string error =
        session.initialize(std::chrono::milliseconds(static_cast<long>(init_timeout_s * 1000.0)));
    if (!error.empty()) {
      std::cerr << "omni-tmc200: " << error << '\n';
      return 1;
    }
    const auto print = [](const nlohmann::ordered_json& j) { std::cout << j.dump() << std::endl; };
    if (*init) {
      auto j = tools::tmc200::statusJson(session.driver());
      j["init_s"] = session.elapsed();
      print(j);
    } else if (*status) {
      session.run(0.3, Eigen::Vector3d::Zero(), 0, nullptr);
      print(tools::tmc200::statusJson(session.driver()));
    } else if (*set) {
      session.run(set_seconds, toVector(set_speeds), 0, nullptr);
      auto j = tools::tmc200::statusJson(session.driver());
      const auto& fb = session.driver().latestFeedback();
      j["feedback"] = fb ? nlohmann::ordered_json(tools::tmc200::feedbackJson(*fb, session.elapsed()))
                         : nlohmann::ordered_json(nullptr);
      print(j);
    } else if (*kick) {
      std::optional<hw::tmc200::KickPulse> pulse;
      // One cycle to fire, then long enough for the pulse to end and SP1L 0 to be answered.
      session.run(0.1 + std::chrono::duration<double>(cfg.kicker.duration_step * 64).count(), Eigen::Vector3d::Zero(),
                  strength, [&](const hw::tmc200::CycleResult& r, double) {
                    if (r.kick) pulse = r.kick;
                  });
      if (!pulse) {
        std::cerr << "omni-tmc200: the kick was not fired (kicker not ready)\n";
        return 1;
      }
      nlohmann::ordered_json j;
      j["strength"] = pulse->strength;
      j["duration_code"] = pulse->duration_code;
      j["level"] = pulse->levelFraction();
      j["duration_ms"] = std::chrono::duration<double, std::milli>(pulse->duration).count();
      j["port_value"] = pulse->port_value;
      j["status"] = tools::tmc200::statusJson(session.driver());
      print(j);
    } else if (*log) {
      session.run(log_seconds, toVector(log_speeds), 0, [&](const hw::tmc200::CycleResult& r, double t) {
        if (r.new_feedback > 0 && r.feedback) print(tools::tmc200::feedbackJson(*r.feedback, t));
      });
    }
    session.driver().close();
    const auto& s = session.driver().status();
    if (s.counters.port_errors > 0) {
      std::cerr << "omni-tmc200: " << s.last_error << '\n';
      return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "omni-tmc200: " << e.what() << '\n';
    return 1;
  }
}

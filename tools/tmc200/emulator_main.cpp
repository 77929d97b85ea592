// omni-tmc200-emulator: a TMC200 board model on a pseudo-terminal, in real time. Prints the
// path to open (the pty, or --link) as its first line, then runs until SIGINT/SIGTERM.

#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>
#include <string>

#include "tmc200/emulator_host.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"omni-tmc200-emulator: an emulated TMC200 motor board on a pty; prints its path"};
  omni::hw::tmc200::EmulatorConfig cfg;
  omni::hw::tmc200::EmulatorHostOptions host_options;
  std::string line_end = "crlf";
  app.add_option("--link", host_options.symlink_path, "also create this symlink to the pty");
  app.add_option("--seed", cfg.faults.seed, "fault injection seed")->capture_default_str();
  app.add_option("--drop", cfg.faults.drop_answer, "probability of a dropped answer")->check(CLI::Range(0.0, 1.0));
  app.add_option("--garble", cfg.faults.garble_byte, "probability of a garbled answer byte")->check(CLI::Range(0.0, 1.0));
  app.add_option("--delay", cfg.faults.delay, "probability of a 30 ms delayed answer")->check(CLI::Range(0.0, 1.0));
  app.add_option("--reset", cfg.faults.reset, "probability of a board reset per command")->check(CLI::Range(0.0, 1.0));
  app.add_option("--line-end", line_end, "answer line end: lf, crlf or lfcr")
      ->check(CLI::IsMember({"lf", "crlf", "lfcr"}))->capture_default_str();
  app.add_option("--power-on-level", cfg.power_on_send_level, "SSEND after power-on (0..5)")->check(CLI::Range(0, 5));
  bool no_thermal = false;
  app.add_flag("--no-thermal-groups", no_thermal, "leave TEM and SS out of the feedback (older firmware)");
  CLI11_PARSE(app, argc, argv);
  cfg.line_end = line_end == "lf" ? "\n" : line_end == "crlf" ? "\r\n" : "\n\r";
  cfg.report_thermal = !no_thermal;
  try {
    omni::hw::tmc200::EmulatorHost host(cfg, host_options);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::cout << host.path() << std::endl;
    host.runRealtime([] { return g_stop == 0; });
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "omni-tmc200-emulator: " << e.what() << '\n';
    return 1;
  }
}

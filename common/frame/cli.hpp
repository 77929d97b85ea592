#pragma once
// The command line and start-up every service's main() shares.
//
// Options (CLI11):
//   -c, --config FILE        the YAML config file (deploy/config/robot.yaml)
//   --team NAME|ID           the team: a slot number 0|1 sets team.slot, anything else team.name
//   --robot N                the robot's number (sets `robot`)
//   --log-level LEVEL        trace|debug|info|warn|error|off, default warn: quiet by default,
//                            precise on error
//   --set KEY=VALUE          override one config key; repeatable
//   --print-config           print the effective configuration (values, origins, meanings), exit
//   -h, --help
// Config values merge as defaults < --config FILE < --set (in order) < --team < --robot.
//
// runService() runs a service's body inside that frame and maps failures to exit codes:
//   0  success, or --help / --print-config
//   1  any other exception from the body: one line "<name>: error: <what>" on stderr
//   2  a usage error: CLI11's message for a bad command line, or one line
//      "<name>: config error: <file>:<line>: <key>: <problem>" for a ConfigError
//
//   int main(int argc, char** argv) {
//     omni::frame::ServiceSpec spec("tactics", "behaviours, path planning and motion control");
//     spec.declare_config = [](omni::frame::ConfigSchema& s) {
//       s.choice("tactics.controller", {"op", "vv"}, "path following method").defaults("op");
//     };
//     double rate = 50.0;
//     spec.add_options = [&](CLI::App& app) { app.add_option("--rate", rate, "cycles per s"); };
//     return omni::frame::runService(argc, argv, spec, [&](omni::frame::ServiceContext& ctx) {
//       const auto method = ctx.config.get<std::string>("tactics.controller");
//       ...
//       return 0;
//     });
//   }

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frame/clock.hpp"
#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "frame/health_stats.hpp"
#include "frame/logging.hpp"

namespace CLI {
class App;
}
namespace spdlog {
class logger;
}

namespace omni::frame {

/// Exit codes of runService.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

/// The frame's options as parsed, before the configuration is loaded.
struct CommandLine {
  std::optional<std::string> config_file;
  std::optional<std::string> team;   ///< as given: "0", "1" or a name
  std::optional<std::string> robot;  ///< as given; checked as the config key `robot`
  LogLevel log_level = LogLevel::Warn;
  std::vector<std::string> sets;  ///< each --set, "key=value", in order
  bool print_config = false;

  /// The overrides in the order they apply: every --set, then --team, then --robot. Throws
  /// ConfigError for a --set without '='.
  std::vector<ConfigOverride> overrides() const;
};

/// Adds the frame's options to `app`, storing what is parsed in `out` (which must outlive the
/// parse). runService does this; call it yourself only to build a command line by hand.
void addFrameOptions(CLI::App& app, CommandLine& out);

/// What a service tells the frame about itself.
struct ServiceSpec {
  ServiceSpec(std::string name_, std::string description_,
              ServiceScope scope_ = ServiceScope::Robot)
      : name(std::move(name_)), description(std::move(description_)), scope(scope_) {}

  std::string name;         ///< process name, e.g. "tactics"; also its config section
  std::string description;  ///< one line for --help
  ServiceScope scope;
  /// Declares the service's own keys (the frame's keys are declared already). Optional.
  std::function<void(ConfigSchema&)> declare_config;
  /// Adds the service's own command-line options; include <CLI/CLI.hpp> to write it. Optional.
  std::function<void(CLI::App&)> add_options;
};

/// The schema runService validates against: the frame keys, the service's keys, and every
/// other section of serviceSections() skipped (so one file serves all processes of a robot).
/// Useful in tests that check a config file against a service.
ConfigSchema serviceSchema(const ServiceSpec& spec);

/// Everything a service body gets: its configuration, identity, logger, clock and health.
/// Not copyable or movable (the clock reports into `health`).
struct ServiceContext {
  /// Builds the clock for frame.time_mode (a lockstep clock's regressions are counted as
  /// kTimeRegressions, reported as the last error and logged, rate-limited). Throws
  /// std::invalid_argument for a null log.
  ServiceContext(std::string name, CommandLine command_line, Config config, FrameSettings frame,
                 std::shared_ptr<spdlog::logger> log);
  ~ServiceContext();
  ServiceContext(const ServiceContext&) = delete;
  ServiceContext& operator=(const ServiceContext&) = delete;

  std::string name;
  CommandLine command_line;
  Config config;
  FrameSettings frame;
  std::shared_ptr<spdlog::logger> log;
  HealthStats health;
  /// RealtimeClock or LockstepClock (then also reachable as `lockstep`).
  std::unique_ptr<Clock> clock;
  LockstepClock* lockstep = nullptr;

 private:
  std::unique_ptr<RateLimitedLog> regression_log_;
};

/// The service's body: returns the process's exit code.
using ServiceBody = std::function<int(ServiceContext&)>;

/// Parses the command line, loads and validates the configuration, sets up logging (stderr,
/// tagged with name, team and robot), builds the context and runs `body`; see the top of this
/// file for the exit codes. Messages go to std::cout (help, --print-config) and std::cerr.
int runService(int argc, const char* const* argv, const ServiceSpec& spec, const ServiceBody& body);

}  // namespace omni::frame

#include "frame/cli.hpp"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>

#include "frame/config_text.hpp"

namespace omni::frame {

namespace {

bool isSlotNumber(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

LogIdentity logIdentity(const std::string& name, const FrameSettings& frame) {
  LogIdentity who;
  who.process = name;
  if (frame.scope != ServiceScope::Field) {
    who.team_slot = frame.team_slot;
    who.team_name = frame.team_name;
  }
  if (frame.scope == ServiceScope::Robot) who.robot = frame.robot;
  return who;
}

// One line, whatever the exception carried.
std::string flatten(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<ConfigOverride> CommandLine::overrides() const {
  std::vector<ConfigOverride> out;
  out.reserve(sets.size() + 2);
  for (const auto& s : sets) out.push_back(parseOverride(s, "--set"));
  if (team) {
    out.push_back(ConfigOverride{isSlotNumber(*team) ? "team.slot" : "team.name", *team, "--team"});
  }
  if (robot) out.push_back(ConfigOverride{"robot", *robot, "--robot"});
  return out;
}

void addFrameOptions(CLI::App& app, CommandLine& out) {
  app.add_option_function<std::string>(
         "-c,--config", [&out](const std::string& v) { out.config_file = v; },
         "YAML config file (see deploy/config/robot.yaml)")
      ->type_name("FILE");
  app.add_option_function<std::string>(
         "--team", [&out](const std::string& v) { out.team = v; },
         "team slot 0|1 (sets team.slot) or team name (sets team.name)")
      ->type_name("NAME|ID");
  app.add_option_function<std::string>(
         "--robot", [&out](const std::string& v) { out.robot = v; },
         "robot number in the team, 1..8 (sets robot)")
      ->type_name("N");
  app.add_option_function<std::string>(
         "--log-level",
         [&out](const std::string& v) {
           out.log_level = parseLogLevel(v).value_or(LogLevel::Warn);
         },
         "stderr log level; quiet by default, precise on error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->type_name("LEVEL")
      ->default_str("warn");
  app.add_option("--set", out.sets, "override a config key, e.g. --set tactics.controller=vv")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->take_all();
  app.add_flag("--print-config", out.print_config,
               "print the effective configuration with origins and meanings, then exit");
  app.footer(
      "Configuration: defaults < --config FILE < --set KEY=VALUE < --team/--robot. "
      "Exit codes: 0 ok, 1 failure, 2 usage or configuration error.");
}

ConfigSchema serviceSchema(const ServiceSpec& spec) {
  ConfigSchema schema;
  declareFrameKeys(schema, spec.scope);
  if (spec.declare_config) spec.declare_config(schema);
  for (const auto& section : serviceSections()) {
    if (section != spec.name && !schema.declares(section)) schema.skipSection(section);
  }
  return schema;
}

ServiceContext::ServiceContext(std::string name_, CommandLine command_line_, Config config_,
                               FrameSettings frame_, std::shared_ptr<spdlog::logger> log_)
    : name(std::move(name_)),
      command_line(std::move(command_line_)),
      config(std::move(config_)),
      frame(std::move(frame_)),
      log(std::move(log_)),
      health(name),
      clock(makeClock(frame.time_mode)) {
  if (!log) throw std::invalid_argument("ServiceContext: log must not be null");
  lockstep = dynamic_cast<LockstepClock*>(clock.get());
  if (lockstep != nullptr) {
    regression_log_ = std::make_unique<RateLimitedLog>(
        log, "ignored {} messages whose time went back", std::chrono::seconds(5));
    lockstep->onRegression([this](const TimeRegression& r) {
      const std::string what = "message time " + std::to_string(r.message_ns) +
                               " ns is before the clock's " + std::to_string(r.clock_ns) + " ns";
      health.count(kTimeRegressions);
      health.reportError(r.clock_ns, what);
      regression_log_->record(r.clock_ns, what);
    });
  }
}

ServiceContext::~ServiceContext() {
  if (lockstep != nullptr) lockstep->onRegression({});
}

int runService(int argc, const char* const* argv, const ServiceSpec& spec,
               const ServiceBody& body) {
  try {
    CLI::App app{spec.description, spec.name};
    CommandLine command_line;
    addFrameOptions(app, command_line);
    if (spec.add_options) spec.add_options(app);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // --help is a ParseError with exit code 0; everything else is a usage error.
      const int code = app.exit(e);
      return code == 0 ? kExitOk : kExitUsage;
    }

    const ConfigSchema schema = serviceSchema(spec);
    const std::vector<ConfigOverride> overrides = command_line.overrides();
    Config config = command_line.config_file ? schema.load(*command_line.config_file, overrides)
                                             : schema.defaults(overrides);
    if (command_line.print_config) {
      std::cout << config.toYaml() << std::flush;
      return kExitOk;
    }
    const FrameSettings frame = readFrameSettings(config, spec.scope);
    auto log = setupLogging(logIdentity(spec.name, frame), command_line.log_level);
    ServiceContext context(spec.name, std::move(command_line), std::move(config), frame,
                           std::move(log));
    return body(context);
  } catch (const ConfigError& e) {
    std::cerr << spec.name << ": config error: " << e.what() << std::endl;
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << spec.name << ": error: " << flatten(e.what()) << std::endl;
    return kExitFailure;
  } catch (...) {
    std::cerr << spec.name << ": error: unknown exception" << std::endl;
    return kExitFailure;
  }
}

}  // namespace omni::frame

// runService: the command line, the merge of config sources, and the mapping of failures to
// exit codes and one-line messages. Each run happens in a forked child (runService installs the
// process's default logger), with its stdout and stderr captured in files.

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "frame/cli.hpp"
#include "frame_test_support.hpp"

namespace omni::frame {
namespace {

struct ChildRun {
  int code = -1;
  std::string out;
  std::string err;
};

std::string readAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs runService(args...) in a child process and returns its exit code and output.
ChildRun runChild(const std::vector<std::string>& args, const ServiceSpec& spec,
                  const ServiceBody& body) {
  const test::TempDir dir;
  const auto out_file = dir.path() / "stdout";
  const auto err_file = dir.path() / "stderr";
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = fork();
  if (pid == 0) {
    std::FILE* out = std::freopen(out_file.c_str(), "w", stdout);
    std::FILE* err = std::freopen(err_file.c_str(), "w", stderr);
    if (out == nullptr || err == nullptr) _exit(120);
    std::vector<const char*> argv{spec.name.c_str()};
    for (const auto& a : args) argv.push_back(a.c_str());
    const int code = runService(static_cast<int>(argv.size()), argv.data(), spec, body);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    _exit(code);
  }
  ChildRun run;
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) return run;
  run.code = WEXITSTATUS(status);
  run.out = readAll(out_file);
  run.err = readAll(err_file);
  return run;
}

ServiceSpec tactics(double* rate = nullptr) {
  ServiceSpec spec("tactics", "behaviours and motion control");
  spec.declare_config = [](ConfigSchema& s) {
    s.choice("tactics.controller", {"op", "vv"}, "path following method").defaults("op");
    s.number("tactics.max_speed", "desired speed [m/s]").range(0.1, 5).defaults(1.0);
  };
  if (rate != nullptr) {
    spec.add_options = [rate](CLI::App& app) {
      app.add_option("--rate", *rate, "cycles per second");
    };
  }
  return spec;
}

// A body that prints what it was given and succeeds.
int printSettings(ServiceContext& ctx) {
  std::cout << "controller=" << ctx.config.get<std::string>("tactics.controller")
            << " speed=" << ctx.config.get<double>("tactics.max_speed")
            << " team=" << ctx.frame.team_slot << "/" << ctx.frame.team_name
            << " robot=" << ctx.frame.robot << " mode=" << toString(ctx.frame.time_mode) << "\n";
  return 0;
}

TEST(RunService, ConfigErrorIsOneLineOnStderrAndExitCode2) {
  const test::TempDir dir;
  const auto file = dir.write("robot.yaml", "robot: 2\ntactics:\n  controller: xx\n");
  const ChildRun r = runChild({"--config", file.string()}, tactics(), [](ServiceContext&) {
    std::cout << "body ran\n";
    return 0;
  });
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "tactics: config error: " + file.string() +
                       ":3: tactics.controller: expected one of op|vv, got 'xx'\n");
  EXPECT_EQ(r.out, "");  // the body did not run
}

TEST(RunService, UnknownKeyInTheFileSuggestsTheKnownOne) {
  const test::TempDir dir;
  const auto file = dir.write("robot.yaml", "robot: 2\ntactics:\n  contoller: vv\n");
  const ChildRun r = runChild({"-c", file.string()}, tactics(), printSettings);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err,
            "tactics: config error: " + file.string() +
                ":3: tactics.contoller: unknown key 'contoller' (did you mean 'controller'?)\n");
}

TEST(RunService, MissingRobotNumberIsAConfigError) {
  const ChildRun r = runChild({}, tactics(), printSettings);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(
      r.err,
      "tactics: config error: (no config file): robot: missing required key: the robot's "
      "number in its team (the shirt number); --robot N sets it (expected an integer in [1, 8])\n");
}

TEST(RunService, BadOverridesAreConfigErrors) {
  const ChildRun set =
      runChild({"--robot", "2", "--set", "tactics.max_speed=-3"}, tactics(), printSettings);
  EXPECT_EQ(set.code, 2);
  EXPECT_EQ(
      set.err,
      "tactics: config error: --set: tactics.max_speed: expected a number in [0.1, 5], got -3\n");

  const ChildRun no_eq =
      runChild({"--robot", "2", "--set", "tactics.max_speed"}, tactics(), printSettings);
  EXPECT_EQ(no_eq.code, 2);
  EXPECT_EQ(no_eq.err,
            "tactics: config error: --set: 'tactics.max_speed' is not of the form key=value\n");

  const ChildRun robot = runChild({"--robot", "9"}, tactics(), printSettings);
  EXPECT_EQ(robot.code, 2);
  EXPECT_EQ(robot.err,
            "tactics: config error: --robot: robot: expected an integer in [1, 8], got 9\n");

  const ChildRun team = runChild({"--robot", "1", "--team", "7"}, tactics(), printSettings);
  EXPECT_EQ(team.code, 2);
  EXPECT_EQ(team.err,
            "tactics: config error: --team: team.slot: expected an integer in [0, 1], got 7\n");
}

TEST(RunService, MergeOrderDefaultsFileSetThenTeamAndRobot) {
  const test::TempDir dir;
  const auto file = dir.write("robot.yaml",
                              "team: {slot: 0, name: attempto}\nrobot: 2\n"
                              "tactics:\n  controller: vv\n  max_speed: 2\n");
  const ChildRun r = runChild({"--config", file.string(), "--set", "tactics.max_speed=3", "--set",
                               "robot=4", "--robot", "5", "--team", "1"},
                              tactics(), printSettings);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "controller=vv speed=3 team=1/attempto robot=5 mode=realtime\n");
  EXPECT_EQ(r.err, "");  // quiet by default

  const ChildRun name =
      runChild({"--robot", "3", "--team", "tribots", "--set", "time.mode=lockstep"}, tactics(),
               printSettings);
  EXPECT_EQ(name.code, 0) << name.err;
  EXPECT_EQ(name.out, "controller=op speed=1 team=0/tribots robot=3 mode=lockstep\n");
}

TEST(RunService, CommandLineParseErrorsExitWith2) {
  const ChildRun unknown = runChild({"--bogus"}, tactics(), printSettings);
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("--bogus"), std::string::npos) << unknown.err;
  EXPECT_EQ(unknown.out, "");

  const ChildRun level =
      runChild({"--robot", "1", "--log-level", "loud"}, tactics(), printSettings);
  EXPECT_EQ(level.code, 2);
  EXPECT_NE(level.err.find("--log-level"), std::string::npos) << level.err;

  const ChildRun missing = runChild({"--config"}, tactics(), printSettings);
  EXPECT_EQ(missing.code, 2);
}

TEST(RunService, HelpListsFrameAndServiceOptionsAndExitsWith0) {
  double rate = 50.0;
  const ChildRun r = runChild({"--help"}, tactics(&rate), printSettings);
  EXPECT_EQ(r.code, 0);
  for (const char* option : {"--config", "--team", "--robot", "--log-level", "--set",
                             "--print-config", "--rate", "behaviours and motion control"}) {
    EXPECT_NE(r.out.find(option), std::string::npos) << option << "\n" << r.out;
  }
}

TEST(RunService, ServiceOptionsReachTheBody) {
  double rate = 50.0;
  const ChildRun r =
      runChild({"--robot", "1", "--rate", "25"}, tactics(&rate), [&](ServiceContext&) {
        std::cout << "rate=" << rate << "\n";
        return 0;
      });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "rate=25\n");
}

TEST(RunService, OtherExceptionsAreOneErrorLineAndExitCode1) {
  const ChildRun r = runChild({"--robot", "1"}, tactics(), [](ServiceContext&) -> int {
    throw std::runtime_error("serial port /dev/ttyUSB0: no such device\nsecond line");
  });
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "tactics: error: serial port /dev/ttyUSB0: no such device; second line\n");
}

TEST(RunService, ConfigErrorFromTheBodyAlsoExitsWith2) {
  const ChildRun r = runChild({"--robot", "1"}, tactics(), [](ServiceContext&) -> int {
    throw ConfigError("robot.yaml", 7, "tactics.path", "expected an existing waypoint file");
  });
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(
      r.err,
      "tactics: config error: robot.yaml:7: tactics.path: expected an existing waypoint file\n");
}

TEST(RunService, TheBodysExitCodeIsTheProcesssExitCode) {
  const ChildRun r = runChild({"--robot", "1"}, tactics(), [](ServiceContext&) { return 7; });
  EXPECT_EQ(r.code, 7);
}

TEST(RunService, PrintConfigShowsValuesWithOriginsAndExits) {
  const ChildRun r = runChild({"--robot", "6", "--set", "tactics.controller=vv", "--print-config"},
                              tactics(), [](ServiceContext&) { return 5; });
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("robot: 6  # --robot - "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  controller: vv  # --set - path following method\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("  mode: realtime  # default - "), std::string::npos) << r.out;
}

TEST(RunService, LogsGoToStderrTaggedAndFilteredByLevel) {
  const auto body = [](ServiceContext& ctx) {
    ctx.log->info("info line");
    spdlog::warn("warn line via the default logger");
    return 0;
  };
  const ChildRun quiet = runChild({"--robot", "3", "--team", "attempto"}, tactics(), body);
  EXPECT_EQ(quiet.code, 0);
  EXPECT_EQ(quiet.err.find("info line"), std::string::npos) << quiet.err;
  EXPECT_NE(quiet.err.find("[tactics team 0 (attempto) robot 3] warn line via the default logger"),
            std::string::npos)
      << quiet.err;

  const ChildRun verbose = runChild({"--robot", "3", "--log-level", "info"}, tactics(), body);
  EXPECT_NE(verbose.err.find("[tactics team 0 (omniteam) robot 3] info line"), std::string::npos)
      << verbose.err;

  const ChildRun off = runChild({"--robot", "3", "--log-level", "off"}, tactics(), body);
  EXPECT_EQ(off.err, "");
}

TEST(RunService, TeamLevelProcessNeedsNoRobot) {
  const ServiceSpec spec("referee_bridge", "RefBox client", ServiceScope::Team);
  const ChildRun r = runChild({"--team", "1"}, spec, [](ServiceContext& ctx) {
    spdlog::warn("up");
    std::cout << "robot=" << ctx.frame.robot << "\n";
    return 0;
  });
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "robot=0\n");
  EXPECT_NE(r.err.find("[referee_bridge team 1 (omniteam)] up"), std::string::npos) << r.err;
}

TEST(CommandLineOverrides, OrderIsSetsThenTeamThenRobot) {
  CommandLine cl;
  cl.sets = {"a=1", "b.c=x=y"};
  cl.team = "1";
  cl.robot = "4";
  const auto o = cl.overrides();
  ASSERT_EQ(o.size(), 4u);
  EXPECT_EQ(o[0].key, "a");
  EXPECT_EQ(o[1].key, "b.c");
  EXPECT_EQ(o[1].value, "x=y");
  EXPECT_EQ(o[2].key, "team.slot");
  EXPECT_EQ(o[2].source, "--team");
  EXPECT_EQ(o[3].key, "robot");
  EXPECT_EQ(o[3].source, "--robot");
  cl.team = "attempto";
  EXPECT_EQ(cl.overrides()[2].key, "team.name");
}

TEST(ServiceSchema, SkipsTheOtherProcessesSectionsButNotItsOwn) {
  const ConfigSchema s = serviceSchema(tactics());
  const Config c = s.parse(
      "robot: 1\ntactics:\n  controller: vv\nrobot_server:\n  anything: 1\nfield_sim: {x: 2}\n",
      "f");
  EXPECT_EQ(c.get<std::string>("tactics.controller"), "vv");
  try {
    s.parse("robot: 1\ntactics:\n  kicker: 1\n", "f");
    FAIL() << "own section not checked";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "f:3: tactics.kicker: unknown key 'kicker' (allowed here: controller, max_speed)");
  }
}

TEST(ServiceContext, LockstepRegressionsReachHealthAndTheLogOncePerWindow) {
  test::CapturedLog captured;
  captured.logger->set_pattern("%v");
  const ConfigSchema schema = serviceSchema(tactics());
  Config config = schema.defaults({{"robot", "2"}, {"time.mode", "lockstep"}});
  const FrameSettings frame = readFrameSettings(config, ServiceScope::Robot);
  ServiceContext ctx("tactics", CommandLine{}, std::move(config), frame, captured.logger);
  ASSERT_NE(ctx.lockstep, nullptr);
  EXPECT_EQ(ctx.clock.get(), ctx.lockstep);

  ctx.clock->observe(1'000'000'000);
  ctx.clock->observe(980'000'000);  // went back
  ctx.clock->observe(990'000'000);  // still behind
  EXPECT_EQ(ctx.clock->now(), 1'000'000'000);

  const HealthSnapshot h = ctx.health.snapshot(ctx.clock->now());
  EXPECT_EQ(h.counter(kTimeRegressions), 2u);
  ASSERT_TRUE(h.last_error.has_value());
  EXPECT_EQ(h.last_error->time_ns, 1'000'000'000);
  EXPECT_EQ(h.last_error->message, "message time 990000000 ns is before the clock's 1000000000 ns");
  EXPECT_EQ(captured.lines(),
            (std::vector<std::string>{
                "ignored 1 messages whose time went back: message time 980000000 ns is before the "
                "clock's 1000000000 ns (repeats are summarised every 5 s)"}));
}

TEST(ServiceContext, RealtimeModeHasNoLockstepClock) {
  test::CapturedLog captured;
  Config config = serviceSchema(tactics()).defaults({{"robot", "2"}});
  const FrameSettings frame = readFrameSettings(config, ServiceScope::Robot);
  ServiceContext ctx("tactics", CommandLine{}, std::move(config), frame, captured.logger);
  EXPECT_EQ(ctx.lockstep, nullptr);
  const std::int64_t before = ctx.clock->now();
  ctx.clock->observe(0);  // ignored in realtime mode
  EXPECT_GE(ctx.clock->now(), before);
}

}  // namespace
}  // namespace omni::frame

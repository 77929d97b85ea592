// omni-refbox: a test peer that behaves like the MSL RefBox 2.x towards the teams' base stations
// (see README.md). Wiring only: the options, the team table, the TCP server, the drivers (script,
// stdin, arbiter calls from the field domain), the final statistics.
//
// Exit codes: 0 done (or stopped by SIGINT/SIGTERM), 1 a runtime failure (port taken, DDS),
// 2 a usage error (bad option, unreadable team table or script, a script line that does not
// parse).

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "call_inbox.hpp"
#include "dds/domains.hpp"
#include "dds/participant.hpp"
#include "dds/shutdown.hpp"
#include "dds/typed.hpp"
#include "frame/logging.hpp"
#include "msg/matchPubSubTypes.h"
#include "refbox.hpp"
#include "refbox_app.hpp"
#include "script_parser.hpp"
#include "tcp_server.hpp"
#include "team_table.hpp"

namespace {

constexpr int kRuntimeError = 1;
constexpr int kUsageError = 2;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read " + path);
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using ArbiterCallReader =
    omni::dds::Reader<omni::msg::ArbiterCall, omni::msg::ArbiterCallPubSubType>;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "omni-refbox: a test peer that behaves like the MSL RefBox 2.x (TCP server, \\0-framed "
      "JSON). Drive it with --script FILE, --stdin or --auto (arbiter/call on the field domain)."};
  int port = 28097;
  std::string bind = "0.0.0.0";
  std::string teams_file;
  int welcome_delay_ms = 500;
  bool no_welcome = false;
  std::string script_file;
  bool exit_after_script = false;
  bool use_stdin = false;
  bool use_auto = false;
  int wait_teams = 0;
  std::string stats_file;
  std::string log_level = "warn";
  app.add_option("--port", port, "TCP port to listen on (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.add_option("--bind", bind, "IPv4 address to listen on")->capture_default_str();
  app.add_option("--teams", teams_file,
                 "team table (msl_teams.json); default: the copy installed or built next to the "
                 "binary, else the source tree's tools/refbox/msl_teams.json");
  app.add_option("--welcome-delay-ms", welcome_delay_ms,
                 "delay from accepting a connection to its WELCOME (the operator's click)")
      ->check(CLI::Range(0, 3600000))
      ->capture_default_str();
  app.add_flag("--no-welcome", no_welcome,
               "never send WELCOME (a box whose operator never accepts)");
  app.add_option("--script", script_file,
                 "timed commands, one per line: TIME COMMAND [A|B|TEAM_ID] [ROBOT...], e.g. "
                 "\"2.5 KICKOFF A\"");
  app.add_flag("--exit-after-script", exit_after_script, "exit once the last script line is sent");
  app.add_flag("--stdin", use_stdin, "read commands from stdin (type help); end of input quits");
  app.add_flag("--auto", use_auto,
               "send the arbiter's calls (arbiter/call, field domain at $OMNI_DOMAIN_OFFSET)");
  app.add_option("--wait-teams", wait_teams,
                 "start the script and send arbiter calls only once this many teams were "
                 "welcomed (earlier calls wait)")
      ->check(CLI::Range(0, 2))
      ->capture_default_str();
  app.add_option("--stats-json", stats_file,
                 "write the final statistics here (default: one JSON line on stdout at exit)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  omni::dds::ShutdownSignal shutdown;
  const auto log = omni::frame::setupLogging({"omni-refbox", {}, {}, {}},
                                             *omni::frame::parseLogLevel(log_level));

  std::optional<omni::refbox::TeamTable> table;
  omni::refbox::AppOptions options;
  try {
    table = omni::refbox::TeamTable::load(omni::refbox::resolveTeamsFile(teams_file));
    if (!script_file.empty()) {
      options.script = omni::refbox::parseScript(readText(script_file));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omni-refbox: %s\n", e.what());
    return kUsageError;
  }
  options.exit_after_script = exit_after_script;
  options.command_fd = use_stdin ? STDIN_FILENO : -1;
  options.wait_teams = wait_teams;

  omni::refbox::RefBoxOptions box_options;
  if (no_welcome) {
    box_options.welcome_delay.reset();
  } else {
    box_options.welcome_delay = omni::refbox::Millis(welcome_delay_ms);
  }
  omni::refbox::RefBox box(std::move(*table), box_options);

  try {
    omni::refbox::TcpServer server(bind, port);
    log->info("listening on {}:{}", bind, server.port());

    omni::refbox::CallInbox inbox;
    std::optional<omni::dds::Participant> field;
    std::unique_ptr<ArbiterCallReader> calls;
    if (use_auto) {
      field.emplace(omni::dds::fieldDomain(), omni::dds::ParticipantOptions{.name = "omni-refbox"});
      calls = std::make_unique<ArbiterCallReader>(
          *field, omni::dds::TopicId::ArbiterCall,
          [&inbox](ArbiterCallReader& reader) { inbox.push(reader.takeAll()); });
    }

    omni::refbox::RefBoxApp run(box, server, std::move(options), std::cout, log,
                                use_auto ? &inbox : nullptr);
    run.run(shutdown.fd());
    calls.reset();

    const std::string stats = run.stats().dump();
    if (stats_file.empty()) {
      std::cout << stats << std::endl;
    } else {
      std::ofstream out(stats_file);
      out << stats << "\n";
      if (!out) {
        std::fprintf(stderr, "omni-refbox: cannot write %s\n", stats_file.c_str());
        return kRuntimeError;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omni-refbox: %s\n", e.what());
    return kRuntimeError;
  }
  return 0;
}

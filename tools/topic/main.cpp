// omni-topic: `ros2 topic` for this stack. Lists the topics and participants of a domain, echoes
// a topic's samples as JSON lines, measures a topic's receive rate. See README.md.
//
// Exit codes: 0 done (or interrupted by SIGINT/SIGTERM), 1 DDS failure, 2 usage error (bad
// option, unknown topic, a topic the domain does not carry, a bad OMNI_DOMAIN_OFFSET).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "dds/domains.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"

namespace {

using namespace omni;

constexpr int kUsageError = 2;

// A usage error found after parsing: printed, exit 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DomainOptions {
  std::string kind = "robot";
  int team = 0;
  int robot = 1;
  std::optional<int> offset;
};

void addDomainOptions(CLI::App& command, DomainOptions& d) {
  command
      .add_option("--domain", d.kind,
                  "domain kind: robot (of --team/--robot), team (of --team) or field")
      ->check(CLI::IsMember({"robot", "team", "field"}))
      ->capture_default_str();
  command.add_option("--team", d.team, "team slot 0..1")
      ->check(CLI::Range(0, 1))
      ->capture_default_str();
  command.add_option("--robot", d.robot, "robot number 1..8 (robot domain)")
      ->check(CLI::Range(1, dds::kMaxRobotsPerTeam))
      ->capture_default_str();
  command
      .add_option("--offset", d.offset,
                  "domain offset 0.." + std::to_string(dds::kMaxDomainOffset) +
                      " (default: $OMNI_DOMAIN_OFFSET, else 0)")
      ->check(CLI::Range(0, dds::kMaxDomainOffset));
}

dds::DomainKind kindOf(const std::string& text) {
  if (text == "team") {
    return dds::DomainKind::Team;
  }
  if (text == "field") {
    return dds::DomainKind::Field;
  }
  return dds::DomainKind::Robot;
}

struct ChosenDomain {
  dds::Domain domain;
  std::string heading;  // e.g. "robot domain 3 (team 0, robot 1, offset 0)"
};

ChosenDomain chooseDomain(const DomainOptions& d) {
  int offset = 0;
  try {
    offset = d.offset ? *d.offset : dds::domainOffsetFromEnvironment();
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(dds::kDomainOffsetEnv) + ": " + e.what());
  }
  const std::string at_offset = "offset " + std::to_string(offset);
  switch (kindOf(d.kind)) {
    case dds::DomainKind::Team: {
      const dds::Domain domain = dds::teamDomain(d.team, offset);
      return {domain,
              dds::describe(domain) + " (team " + std::to_string(d.team) + ", " + at_offset + ")"};
    }
    case dds::DomainKind::Field: {
      const dds::Domain domain = dds::fieldDomain(offset);
      return {domain, dds::describe(domain) + " (" + at_offset + ")"};
    }
    case dds::DomainKind::Robot:
      break;
  }
  const dds::Domain domain = dds::robotDomain(d.team, d.robot, offset);
  return {domain, dds::describe(domain) + " (team " + std::to_string(d.team) + ", robot " +
                      std::to_string(d.robot) + ", " + at_offset + ")"};
}

std::string carryingDomains(const dds::TopicSpec& spec) {
  std::string out;
  for (const dds::DomainKind kind :
       {dds::DomainKind::Robot, dds::DomainKind::Team, dds::DomainKind::Field}) {
    if (dds::carriedOn(spec, kind)) {
      out += (out.empty() ? "" : ", ") + std::string(dds::toString(kind));
    }
  }
  return out;
}

const dds::TopicSpec& chooseTopic(const std::string& name, const dds::Domain& domain) {
  const dds::TopicSpec* spec = dds::findTopic(name);
  if (spec == nullptr) {
    std::size_t width = 0;
    for (const dds::TopicSpec& s : dds::topicTable()) {
      width = std::max(width, s.name.size());
    }
    std::string message = "unknown topic \"" + name + "\"; the topics are:";
    for (const dds::TopicSpec& s : dds::topicTable()) {
      message += "\n  " + std::string(s.name) + std::string(width - s.name.size(), ' ') + "  " +
                 std::string(s.type_name) + "  (" + carryingDomains(s) + ")";
    }
    throw UsageError(message);
  }
  if (!dds::carriedOn(*spec, domain.kind)) {
    throw UsageError("topic " + name + " is not carried on the " +
                     std::string(dds::toString(domain.kind)) +
                     " domain; it is on: " + carryingDomains(*spec) + " (--domain)");
  }
  return *spec;
}

std::chrono::milliseconds seconds(double s) {
  return std::chrono::milliseconds(static_cast<long long>(std::llround(s * 1000.0)));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"omni-topic: inspect the stack's DDS topics (like ros2 topic)"};
  app.require_subcommand(1);

  DomainOptions list_domain;
  double discovery_s = 2.0;
  bool list_json = false;
  auto* list = app.add_subcommand(
      "list", "the topics (type, writers, readers) and the participants seen on a domain");
  addDomainOptions(*list, list_domain);
  list->add_option("--discovery", discovery_s, "seconds to wait for discovery")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  list->add_flag("--json", list_json, "print one JSON object instead of text");

  DomainOptions echo_domain;
  std::string echo_topic;
  std::size_t count = 0;
  std::size_t array_limit = omni::tools::topic::JsonOptions{}.array_limit;
  auto* echo = app.add_subcommand("echo", "print each sample of a topic as one JSON line");
  echo->add_option("topic", echo_topic, "topic name, e.g. robot/odometry")->required();
  addDomainOptions(*echo, echo_domain);
  echo->add_option("--count", count, "stop after this many samples (default: until Ctrl-C)")
      ->check(CLI::Validator(
          [](std::string& text) {
            const bool digits =
                !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
            return digits && text.find_first_not_of('0') != std::string::npos
                       ? std::string()
                       : "must be a positive whole number, got " + text;
          },
          "POSITIVE"));
  echo->add_option("--array-limit", array_limit,
                   "show sequences longer than this as {\"length\", \"first\"}; 0: never")
      ->capture_default_str();

  DomainOptions hz_domain;
  std::string hz_topic;
  double window_s = 5.0;
  auto* hz = app.add_subcommand("hz", "print a topic's receive rate every second");
  hz->add_option("topic", hz_topic, "topic name, e.g. robot/odometry")->required();
  addDomainOptions(*hz, hz_domain);
  hz->add_option("--window", window_s, "seconds of arrivals the statistics cover")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kUsageError;
  }

  // A closed stdout (`| head`) shows as a failed write, and the command ends cleanly.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    dds::ShutdownSignal shutdown;  // before any Fast DDS thread exists
    if (*list) {
      const ChosenDomain chosen = chooseDomain(list_domain);
      return tools::topic::runList(chosen.domain, chosen.heading, seconds(discovery_s), list_json,
                                   shutdown);
    }
    if (*echo) {
      const ChosenDomain chosen = chooseDomain(echo_domain);
      const dds::TopicSpec& spec = chooseTopic(echo_topic, chosen.domain);
      std::optional<std::size_t> limit;
      if (echo->count("--count") > 0) {
        limit = count;
      }
      return tools::topic::runEcho(chosen.domain, spec, limit, {.array_limit = array_limit},
                                   shutdown);
    }
    const ChosenDomain chosen = chooseDomain(hz_domain);
    const dds::TopicSpec& spec = chooseTopic(hz_topic, chosen.domain);
    return tools::topic::runHz(chosen.domain, spec, seconds(window_s), shutdown);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "omni-topic: %s\n", e.what());
    return kUsageError;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "omni-topic: %s\n", e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omni-topic: %s\n", e.what());
    return 1;
  }
}

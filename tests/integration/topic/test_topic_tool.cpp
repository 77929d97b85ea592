// omni-topic against a real writer process (omni_topic_test_writer) on the test's own block of
// domain ids: echo prints the samples as JSON lines with the IDL's field names and the written
// values (a best-effort and a reliable transient-local topic), list shows the topics and the
// writer's participant (and nothing of another robot's domain), hz reports a rate near the
// writer's, SIGINT ends the tool with 0; unknown topics and bad options exit 2.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dds/topics.hpp"
#include "support/child_process.hpp"
#include "support/domain_slot.hpp"
#include "topic_test_values.hpp"

namespace omni::test {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr milliseconds kRunTimeout = seconds(15);
constexpr double kWriterRateHz = 20.0;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) {
      out.push_back(line);
    }
  }
  return out;
}

std::string shellQuoted(const std::string& arg) {
  std::string out = "'";
  for (const char c : arg) {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}

// A run of omni-topic with its stdout and stderr in files. The shell only redirects stdout and
// then execs the tool, so signals reach the tool itself.
class ToolRun {
 public:
  ToolRun(const std::vector<std::string>& args, const std::map<std::string, std::string>& env) {
    static std::atomic<int> counter{0};
    const std::string base = ::testing::TempDir() + "omni_topic_" + std::to_string(::getpid()) +
                             "_" + std::to_string(counter++);
    out_path_ = base + ".out";
    err_path_ = base + ".err";
    std::string command = "exec " + shellQuoted(OMNI_TOPIC_TOOL);
    for (const std::string& a : args) {
      command += " " + shellQuoted(a);
    }
    command += " >" + shellQuoted(out_path_);
    child_ = std::make_unique<ChildProcess>("/bin/sh", std::vector<std::string>{"-c", command}, env,
                                            err_path_);
  }
  ~ToolRun() {
    child_.reset();
    std::remove(out_path_.c_str());
    std::remove(err_path_.c_str());
  }

  std::optional<int> wait() { return child_->wait(kRunTimeout); }
  std::optional<int> interrupt() { return child_->stop(SIGINT, kRunTimeout); }
  std::string out() const { return readFile(out_path_); }
  std::string err() const { return readFile(err_path_); }

  /// Waits until stdout holds at least `n` lines of which `pattern` matches; false on timeout.
  bool waitForLines(const std::regex& pattern, std::size_t n) const {
    const auto until = std::chrono::steady_clock::now() + kRunTimeout;
    while (std::chrono::steady_clock::now() < until) {
      std::size_t matching = 0;
      for (const std::string& line : lines(out())) {
        matching += std::regex_search(line, pattern) ? 1 : 0;
      }
      if (matching >= n) {
        return true;
      }
      std::this_thread::sleep_for(milliseconds(50));
    }
    return false;
  }

 private:
  std::string out_path_;
  std::string err_path_;
  std::unique_ptr<ChildProcess> child_;
};

// The environment that puts a process on the slot's block of domain ids.
std::map<std::string, std::string> on(const DomainSlot& slot) {
  return {{"OMNI_DOMAIN_OFFSET", std::to_string(slot.offset())}};
}

// The writer process on robot domain (team 0, robot 1) of the slot.
std::unique_ptr<ChildProcess> startWriter(const DomainSlot& slot) {
  return std::make_unique<ChildProcess>(
      OMNI_TOPIC_TEST_WRITER, std::vector<std::string>{std::to_string(kWriterRateHz)}, on(slot));
}

TEST(TopicTool, EchoPrintsOdometrySamplesAsJsonLines) {
  DomainSlot slot;
  auto writer = startWriter(slot);
  ToolRun run({"echo", "robot/odometry", "--count", "3"}, on(slot));
  const auto status = run.wait();
  ASSERT_TRUE(exitedWith(status, 0)) << describeStatus(status) << "\n" << run.err();
  const std::vector<std::string> out = lines(run.out());
  ASSERT_EQ(out.size(), 3u) << run.out();
  std::int64_t previous_seq = 0;
  for (const std::string& line : out) {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(line);
    const auto seq = j.at("seq").get<std::uint32_t>();
    EXPECT_GT(seq, previous_seq) << line;
    previous_seq = seq;
    const msg::Odometry sent = odometrySample(seq);
    std::vector<std::string> keys;
    for (const auto& item : j.items()) {
      keys.push_back(item.key());
    }
    EXPECT_EQ(keys, (std::vector<std::string>{"robot", "seq", "stamp_ns", "interval_ns",
                                              "wheel_speeds", "increment"}));
    EXPECT_EQ(j.at("robot"), 1);
    EXPECT_EQ(j.at("stamp_ns").get<std::int64_t>(), sent.stamp_ns());
    EXPECT_EQ(j.at("interval_ns").get<std::int64_t>(), sent.interval_ns());
    ASSERT_TRUE(j.at("wheel_speeds").is_array());
    ASSERT_EQ(j.at("wheel_speeds").size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(j.at("wheel_speeds")[i].get<double>(), sent.wheel_speeds()[i]);
    }
    ASSERT_TRUE(j.at("increment").is_object());
    EXPECT_DOUBLE_EQ(j.at("increment").at("x").get<double>(), sent.increment().x());
    EXPECT_DOUBLE_EQ(j.at("increment").at("y").get<double>(), sent.increment().y());
    EXPECT_DOUBLE_EQ(j.at("increment").at("theta").get<double>(), sent.increment().theta());
  }
}

TEST(TopicTool, EchoReceivesTheReliableTransientLocalRefereeState) {
  DomainSlot slot;
  auto writer = startWriter(slot);
  // The state was written once, when the writer started: a reliable transient-local reader
  // (the table's profile) gets it from the writer's history.
  ToolRun run({"echo", "referee/state", "--count", "1"}, on(slot));
  const auto status = run.wait();
  ASSERT_TRUE(exitedWith(status, 0)) << describeStatus(status) << "\n" << run.err();
  const std::vector<std::string> out = lines(run.out());
  ASSERT_EQ(out.size(), 1u) << run.out();
  const nlohmann::json j = nlohmann::json::parse(out[0]);
  EXPECT_EQ(j.at("stamp_ns"), 123'000'000);
  EXPECT_EQ(j.at("stage"), "STAGE_FIRST_HALF");
  EXPECT_EQ(j.at("last_command"), "COMMAND_KICKOFF");
  EXPECT_EQ(j.at("command_target_team"), 1);
  EXPECT_EQ(j.at("score"), nlohmann::json::array({2, 1}));
  EXPECT_EQ(j.at("set_piece_owner"), 1);
  EXPECT_EQ(j.at("set_piece"), "COMMAND_KICKOFF");
  EXPECT_EQ(j.at("command_counter"), 7);
}

TEST(TopicTool, EchoRunsUntilInterruptedAndExitsWithZero) {
  DomainSlot slot;
  auto writer = startWriter(slot);
  ToolRun run({"echo", "robot/odometry"}, on(slot));
  ASSERT_TRUE(run.waitForLines(std::regex("\"seq\""), 2)) << run.out() << run.err();
  const auto status = run.interrupt();
  EXPECT_TRUE(exitedWith(status, 0)) << describeStatus(status) << "\n" << run.err();
}

TEST(TopicTool, EchoEndsWithZeroWhenItsPipeCloses) {
  DomainSlot slot;
  auto writer = startWriter(slot);
  // `| head -n 1`: the next write after head ended fails, and the tool ends cleanly (instead of
  // dying of SIGPIPE and leaving its shared-memory segments behind).
  const std::string out = ::testing::TempDir() + "omni_topic_pipe_" + std::to_string(::getpid());
  ChildProcess pipeline("/bin/bash",
                        {"-c", "set -o pipefail; " + shellQuoted(OMNI_TOPIC_TOOL) +
                                   " echo robot/odometry | head -n 1 >" + shellQuoted(out)},
                        on(slot));
  const auto status = pipeline.wait(kRunTimeout);
  EXPECT_TRUE(exitedWith(status, 0)) << describeStatus(status);
  const std::vector<std::string> printed = lines(readFile(out));
  ASSERT_EQ(printed.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(printed[0]).at("robot"), 1);
  std::remove(out.c_str());
}

TEST(TopicTool, ListShowsTheTopicsAndTheWritersParticipant) {
  DomainSlot slot;
  auto writer = startWriter(slot);

  ToolRun text({"list"}, on(slot));  // the default discovery time
  const auto text_status = text.wait();
  ASSERT_TRUE(exitedWith(text_status, 0)) << describeStatus(text_status) << "\n" << text.err();
  const std::string listing = text.out();
  const std::string domain = "robot domain " + std::to_string(slot.offset() + 3);
  EXPECT_NE(listing.find(domain), std::string::npos) << listing;
  EXPECT_TRUE(std::regex_search(
      listing, std::regex(R"(robot/odometry +omni::msg::Odometry +1 writer, 0 readers)")))
      << listing;
  EXPECT_TRUE(std::regex_search(
      listing, std::regex(R"(referee/state +omni::msg::RefereeState +1 writer, 0 readers)")))
      << listing;
  EXPECT_TRUE(std::regex_search(
      listing,
      std::regex(R"(topic_test_writer +[0-9a-f.]+ +writes referee/state, robot/odometry)")))
      << listing;
  EXPECT_EQ(listing.find("omni-topic"), std::string::npos) << "lists itself:\n" << listing;

  ToolRun json({"list", "--json", "--discovery", "1.5"}, on(slot));
  const auto json_status = json.wait();
  ASSERT_TRUE(exitedWith(json_status, 0)) << describeStatus(json_status) << "\n" << json.err();
  const nlohmann::json j = nlohmann::json::parse(json.out());
  ASSERT_TRUE(j.at("topics").is_array());
  bool odometry_listed = false;
  for (const auto& t : j.at("topics")) {
    if (t.at("name") == "robot/odometry") {
      odometry_listed = true;
      EXPECT_EQ(t.at("type"), "omni::msg::Odometry");
      EXPECT_EQ(t.at("writers"), 1);
      EXPECT_EQ(t.at("in_table"), true);
    }
  }
  EXPECT_TRUE(odometry_listed) << j.dump(2);
  ASSERT_EQ(j.at("participants").size(), 1u) << j.dump(2);
  EXPECT_EQ(j.at("participants")[0].at("name"), kTestWriterName);
  EXPECT_EQ(j.at("participants")[0].at("writes"),
            nlohmann::json::array({"referee/state", "robot/odometry"}));

  // Robot 2's domain is another domain: nothing of the writer there.
  ToolRun other({"list", "--json", "--robot", "2", "--discovery", "1"}, on(slot));
  const auto other_status = other.wait();
  ASSERT_TRUE(exitedWith(other_status, 0)) << describeStatus(other_status) << "\n" << other.err();
  const nlohmann::json o = nlohmann::json::parse(other.out());
  EXPECT_TRUE(o.at("topics").empty()) << o.dump(2);
  EXPECT_TRUE(o.at("participants").empty()) << o.dump(2);
}

TEST(TopicTool, HzReportsARateNearTheWritersAndExitsWithZeroOnSigint) {
  DomainSlot slot;
  auto writer = startWriter(slot);
  ToolRun run({"hz", "robot/odometry", "--window", "2"}, on(slot));
  const std::regex report(R"(^average rate: ([0-9.]+)$)");
  ASSERT_TRUE(run.waitForLines(report, 3)) << run.out() << run.err();
  const auto status = run.interrupt();
  EXPECT_TRUE(exitedWith(status, 0)) << describeStatus(status) << "\n" << run.err();

  const std::vector<std::string> out = lines(run.out());
  double last_rate = 0.0;
  std::size_t stats_lines = 0;
  for (const std::string& line : out) {
    std::smatch m;
    if (std::regex_search(line, m, report)) {
      last_rate = std::stod(m[1].str());
    }
    if (std::regex_search(
            line,
            std::regex(R"(^\tmin: [0-9.]+s max: [0-9.]+s std dev: [0-9.]+s window: [0-9]+$)"))) {
      ++stats_lines;
    }
  }
  EXPECT_GE(stats_lines, 3u) << run.out();
  // A behaviour check with loose bounds, not a timing benchmark.
  EXPECT_GT(last_rate, 0.5 * kWriterRateHz) << run.out();
  EXPECT_LT(last_rate, 1.5 * kWriterRateHz) << run.out();
}

TEST(TopicTool, UnknownTopicExitsWithTwoAndListsTheTopics) {
  for (const char* command : {"echo", "hz"}) {
    ToolRun run({command, "robot/odometri", "--offset", "0"}, {});
    const auto status = run.wait();
    EXPECT_TRUE(exitedWith(status, 2)) << command << ": " << describeStatus(status);
    const std::string err = run.err();
    EXPECT_NE(err.find("unknown topic \"robot/odometri\""), std::string::npos) << err;
    for (const dds::TopicSpec& spec : dds::topicTable()) {
      EXPECT_NE(err.find("\n  " + std::string(spec.name) + "  "), std::string::npos)
          << spec.name << " missing in:\n"
          << err;
    }
    EXPECT_TRUE(run.out().empty()) << run.out();
  }
}

TEST(TopicTool, UsageErrorsExitWithTwo) {
  struct Case {
    std::vector<std::string> args;
    std::map<std::string, std::string> env;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"echo", "sim/tick", "--domain", "team"}, {}, "not carried on the team domain"},
      {{"list", "--team", "2"}, {}, "--team"},
      {{"list", "--domain", "moon"}, {}, "--domain"},
      {{"hz"}, {}, "topic"},
      {{"echo", "robot/odometry", "--count", "0"}, {}, "positive whole number"},
      {{}, {}, "subcommand"},
      {{"list"}, {{"OMNI_DOMAIN_OFFSET", "999"}}, "OMNI_DOMAIN_OFFSET"},
  };
  for (const Case& c : cases) {
    ToolRun run(c.args, c.env);
    const auto status = run.wait();
    EXPECT_TRUE(exitedWith(status, 2))
        << ::testing::PrintToString(c.args) << ": " << describeStatus(status) << "\n"
        << run.err();
    EXPECT_NE(run.err().find(c.message), std::string::npos)
        << ::testing::PrintToString(c.args) << ":\n"
        << run.err();
  }
}

TEST(TopicTool, EachSubcommandHasHelp) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"list", "--discovery"}, {"echo", "--count"}, {"hz", "--window"}};
  for (const auto& [command, option] : cases) {
    ToolRun run({command, "--help"}, {});
    const auto status = run.wait();
    EXPECT_TRUE(exitedWith(status, 0)) << command << ": " << describeStatus(status);
    const std::string out = run.out();
    EXPECT_NE(out.find(option), std::string::npos) << command << ":\n" << out;
    EXPECT_NE(out.find("--domain"), std::string::npos) << command << ":\n" << out;
    EXPECT_NE(out.find("--offset"), std::string::npos) << command << ":\n" << out;
  }
}

}  // namespace
}  // namespace omni::test

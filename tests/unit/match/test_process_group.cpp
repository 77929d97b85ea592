#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "process_group.hpp"

namespace omni::tools {
namespace {

using namespace std::chrono_literals;

std::filesystem::path logDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("omni_process_group_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

// A shell loop that ends with `on_term` when it gets SIGTERM.
std::vector<std::string> loop(const std::string& on_term) {
  return {"-c", "trap '" + on_term + "' TERM; echo started >&2; while :; do sleep 0.02; done"};
}

void waitForLog(const std::filesystem::path& file) {
  for (int i = 0; i < 500; ++i) {
    if (std::filesystem::exists(file) && std::filesystem::file_size(file) > 0) return;
    std::this_thread::sleep_for(10ms);
  }
}

TEST(ProcessGroup, StopsEveryProcessWithSigtermAndKillsOnlyThoseThatIgnoreIt) {
  ProcessGroup group({{"OMNI_PROCESS_GROUP_TEST", "1"}}, logDir("stop"));
  group.start("polite", "/bin/sh", loop("exit 0"));
  group.start("stubborn", "/bin/sh", loop(""));  // ignores SIGTERM
  waitForLog(group.logOf("polite"));
  waitForLog(group.logOf("stubborn"));
  EXPECT_TRUE(group.exited().empty());
  const StopReport r = group.stopAll(2s);
  EXPECT_EQ(r.stopped, 1);
  ASSERT_EQ(r.killed.size(), 1u);
  EXPECT_EQ(r.killed[0], "stubborn");
  EXPECT_TRUE(r.failed.empty());
  EXPECT_FALSE(r.clean());
  EXPECT_EQ(group.size(), 0u);
}

TEST(ProcessGroup, AnEarlyExitShowsAndCountsAsFailedUnlessItWasZero) {
  ProcessGroup group({}, logDir("exit"));
  group.start("crasher", "/bin/sh", {"-c", "exit 3"});
  group.start("done", "/bin/sh", {"-c", "exit 0"});
  group.start("runner", "/bin/sh", loop("exit 0"));
  std::vector<std::string> dead;
  for (int i = 0; i < 500 && dead.size() < 2; ++i) {
    std::this_thread::sleep_for(10ms);
    dead = group.exited();
  }
  EXPECT_EQ(dead, (std::vector<std::string>{"crasher", "done"}));
  EXPECT_FALSE(group.signal("crasher", SIGTERM));  // already ended
  EXPECT_FALSE(group.signal("nobody", SIGTERM));
  const StopReport r = group.stopAll(5s);
  EXPECT_EQ(r.stopped, 2);  // "done" and "runner"
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_EQ(r.failed[0], "crasher: exited with 3");
  EXPECT_TRUE(r.killed.empty());
}

TEST(ProcessGroup, ChildrenGetTheEnvironmentAndWriteTheirLog) {
  const auto dir = logDir("env");
  {
    ProcessGroup group({{"OMNI_PROCESS_GROUP_TEST", "seven"}}, dir);
    group.start("env", "/bin/sh", {"-c", "echo \"$OMNI_PROCESS_GROUP_TEST\" >&2"});
    EXPECT_THROW(group.start("env", "/bin/sh", {"-c", "true"}), std::invalid_argument);
    for (int i = 0; i < 500 && group.exited().empty(); ++i) std::this_thread::sleep_for(10ms);
    EXPECT_TRUE(group.stopAll(5s).clean());
  }
  std::ifstream in(dir / "env.log");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "seven");
}

}  // namespace
}  // namespace omni::tools

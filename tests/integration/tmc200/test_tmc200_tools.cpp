// The bench tool against the standalone emulator, two real processes on a pty: every command
// of omni-tmc200, its JSON and its exit codes, and the emulator's clean SIGINT exit.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace {

struct ToolRun {
  int exit_code = -1;
  std::string out;
};

// Runs a command through the shell; stdout captured, stderr merged when asked.
ToolRun runShell(const std::string& command) {
  ToolRun r;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<nlohmann::json> jsonLines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

// The emulator as a child process; its first stdout line is the pty path.
class EmulatorProcess {
 public:
  EmulatorProcess() {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    char* argv[] = {const_cast<char*>(OMNI_TMC200_EMULATOR), nullptr};
    if (::posix_spawn(&pid_, OMNI_TMC200_EMULATOR, &actions, nullptr, argv, environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    out_ = fds[0];
    std::string line;
    pollfd p{out_, POLLIN, 0};
    while (line.find('\n') == std::string::npos && ::poll(&p, 1, 10000) > 0) {
      char c[256];
      const ssize_t n = ::read(out_, c, sizeof c);
      if (n <= 0) break;
      line.append(c, static_cast<std::size_t>(n));
    }
    path_ = line.substr(0, line.find('\n'));
  }
  ~EmulatorProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  const std::string& path() const { return path_; }
  // SIGINT, then the exit status (−1 if it did not exit normally).
  int interrupt() {
    ::kill(pid_, SIGINT);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string path_;
};

std::string tool(const std::string& port, const std::string& args) {
  return std::string(OMNI_TMC200_TOOL) + " --port " + port + " " + args;
}

TEST(Tmc200Tools, BenchToolDrivesTheEmulator) {
  EmulatorProcess emulator;
  ASSERT_EQ(emulator.path().rfind("/dev/pts/", 0), 0u) << "'" << emulator.path() << "'";

  const ToolRun init = runShell(tool(emulator.path(), "init"));
  ASSERT_EQ(init.exit_code, 0) << init.out;
  const auto init_json = jsonLines(init.out);
  ASSERT_EQ(init_json.size(), 1u);
  EXPECT_EQ(init_json[0]["state"], "running");
  EXPECT_EQ(init_json[0]["board_mode"], 2);
  EXPECT_EQ(init_json[0]["watchdog_active"], true);

  const ToolRun status = runShell(tool(emulator.path(), "status"));
  ASSERT_EQ(status.exit_code, 0) << status.out;
  const auto s = jsonLines(status.out).at(0);
  EXPECT_GT(s["battery_voltage_v"].get<double>(), 20.0);
  EXPECT_LT(s["battery_voltage_v"].get<double>(), 27.0);
  EXPECT_EQ(s["winding_temperatures_c"].size(), 3u);
  EXPECT_EQ(s["counters"]["garbled_lines"], 0);

  const ToolRun set = runShell(tool(emulator.path(), "set 0.5 -0.5 0.2 --for 1"));
  ASSERT_EQ(set.exit_code, 0) << set.out;
  const auto fb = jsonLines(set.out).at(0)["feedback"];
  ASSERT_TRUE(fb.is_object());
  EXPECT_NEAR(fb["wheel_speeds_mps"][0].get<double>(), 0.5, 0.03);
  EXPECT_NEAR(fb["wheel_speeds_mps"][1].get<double>(), -0.5, 0.03);
  EXPECT_NEAR(fb["wheel_speeds_mps"][2].get<double>(), 0.2, 0.03);

  const ToolRun kick = runShell(tool(emulator.path(), "kick 128"));
  ASSERT_EQ(kick.exit_code, 0) << kick.out;
  const auto k = jsonLines(kick.out).at(0);
  EXPECT_EQ(k["strength"], 128);
  EXPECT_EQ(k["port_value"], 3);
  EXPECT_DOUBLE_EQ(k["duration_ms"].get<double>(), 32.0);

  const ToolRun log_run = runShell(tool(emulator.path(), "log 0.5 --speeds 0.3 0.3 0.3"));
  ASSERT_EQ(log_run.exit_code, 0) << log_run.out;
  const auto lines = jsonLines(log_run.out);
  ASSERT_GE(lines.size(), 5u);
  double previous = -1.0;
  for (const auto& l : lines) {
    EXPECT_GT(l["t_s"].get<double>(), previous);
    previous = l["t_s"].get<double>();
    EXPECT_EQ(l["wheel_speeds_mps"].size(), 3u);
    EXPECT_TRUE(l.contains("odometry_increment"));
  }
  EXPECT_NEAR(lines.back()["wheel_speeds_mps"][0].get<double>(), 0.3, 0.05);

  EXPECT_EQ(emulator.interrupt(), 0);
}

TEST(Tmc200Tools, BenchToolFailsClearlyWithoutABoard) {
  const ToolRun missing = runShell(tool("/dev/omni-no-such-port", "init") + " 2>&1");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.out.find("/dev/omni-no-such-port"), std::string::npos) << missing.out;
  EXPECT_NE(missing.out.find("No such file"), std::string::npos) << missing.out;
  const ToolRun usage = runShell(std::string(OMNI_TMC200_TOOL) + " --port /dev/null frobnicate 2>&1");
  EXPECT_NE(usage.exit_code, 0);
  const ToolRun help = runShell(std::string(OMNI_TMC200_TOOL) + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("log"), std::string::npos);
  // /dev/null opens but is no terminal.
  const ToolRun not_tty = runShell(tool("/dev/null", "init") + " 2>&1");
  EXPECT_NE(not_tty.exit_code, 0);
  EXPECT_NE(not_tty.out.find("not a terminal"), std::string::npos) << not_tty.out;
}

}  // namespace

#pragma once
// The omni-refbox run: the box (refbox.hpp) on its TCP server (tcp_server.hpp), driven by a
// script of timed commands, by a person on stdin, and/or by arbiter calls (call_inbox.hpp),
// until a stop is asked for (the shutdown fd), the person quits (or stdin ends), or the script
// is done with --exit-after-script.
//
// --wait-teams N: the script's clock starts, and arbiter calls are sent, only once N connections
// got their WELCOME (calls arriving earlier wait, in order); with 0 (the default) the script
// starts at once and calls go to whoever is connected (to nobody if no one is).
//
// The box's only clock is the wall clock (steady_clock): a referee box is a real-time peer; its
// welcome delay and the script's times are real seconds.

#include <chrono>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "arbiter_mapping.hpp"
#include "call_inbox.hpp"
#include "refbox.hpp"
#include "script_parser.hpp"
#include "tcp_server.hpp"

namespace spdlog {
class logger;
}

namespace omni::frame {
class RateLimitedLog;
}

namespace omni::refbox {

struct AppOptions {
  std::vector<ScriptEntry> script;
  bool exit_after_script = false;
  /// Read commands from this fd (a person on stdin); -1: none.
  int command_fd = -1;
  int wait_teams = 0;
};

class RefBoxApp : private TcpServer::Handler {
 public:
  /// `inbox` may be null (no --auto); `out` gets the answers to the person at the terminal.
  RefBoxApp(RefBox& box, TcpServer& server, AppOptions options, std::ostream& out,
            std::shared_ptr<spdlog::logger> log, CallInbox* inbox);
  ~RefBoxApp() override;

  /// Runs until `stop_fd` is readable or the run ends by itself; then writes out what is
  /// queued (for at most about a second).
  void run(int stop_fd);

  /// The box's counters plus the drivers' (script lines sent / refused, terminal commands,
  /// arbiter calls sent / duplicate / invalid).
  nlohmann::json stats() const;

 private:
  void onAccept(TcpServer::ConnectionId id, const std::string& address) override;
  void onData(TcpServer::ConnectionId id, std::string_view bytes) override;
  void onClosed(TcpServer::ConnectionId id) override;

  Millis now() const;
  void apply(Actions&& actions);
  bool perform(const ParsedLine& line, const char* source);
  void runScript(Millis now);
  void takeCalls();
  void sendWaitingCalls();
  void readCommands();

  RefBox& box_;
  TcpServer& server_;
  AppOptions options_;
  std::ostream& out_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<frame::RateLimitedLog> invalid_log_;
  std::unique_ptr<frame::RateLimitedLog> rejected_log_;
  CallInbox* inbox_;
  ArbiterCallMapper mapper_;
  std::chrono::steady_clock::time_point start_;
  std::optional<Millis> script_start_;
  std::size_t next_entry_ = 0;
  std::deque<CommandRequest> waiting_calls_;
  std::string command_buffer_;
  bool quit_ = false;

  std::uint64_t script_sent_ = 0;
  std::uint64_t script_refused_ = 0;
  std::uint64_t terminal_commands_ = 0;
  std::uint64_t calls_sent_ = 0;
  std::uint64_t calls_duplicate_ = 0;
  std::uint64_t calls_invalid_ = 0;
  std::uint64_t calls_refused_ = 0;
};

}  // namespace omni::refbox

#pragma once
// Helpers of the omni-refbox integration tests: the box as a child process (driven through a
// FIFO on its stdin, its statistics in a file), a raw TCP client that reads NUL-framed
// messages, the real referee_bridge as a child process, and a referee/state watcher on a team
// domain. Every wait has a generous limit that only guards against a hang.

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/typed.hpp"
#include "msg/refereePubSubTypes.h"
#include "support/child_process.hpp"
#include "support/domain_slot.hpp"

namespace omni::test {

inline constexpr std::chrono::milliseconds kGuard = std::chrono::seconds(20);

/// A TCP port for the test holding `slot`: each slot gets its own ports (k < 19).
int refboxPort(const DomainSlot& slot, int k = 0);

/// The text of a file ("" when missing).
std::string readFile(const std::string& path);

/// Polls `done` every 20 ms until it holds or `limit` passed; returns done().
bool waitUntil(const std::function<bool()>& done, std::chrono::milliseconds limit = kGuard);

/// The box's message bytes (as the real box prints them), without the NUL.
std::string boxMessage(const std::string& command, const std::string& target, int robot = 0);

/// omni-refbox as a child: `args` plus --port, --bind 127.0.0.1, --stats-json; with `stdin_fifo`
/// its stdin is a FIFO the test writes lines into (--stdin is added).
class RefboxProcess {
 public:
  RefboxProcess(const DomainSlot& slot, int port, std::vector<std::string> args,
                bool stdin_fifo = true);
  ~RefboxProcess();

  /// Writes one line to the box's stdin.
  void command(const std::string& line);
  /// Asks for `status` until `ok` holds for the box's stdout; false on timeout.
  bool waitForStatus(const std::function<bool(const std::string&)>& ok);
  /// Waits until `n` connections are welcomed (status shows no side waiting for WELCOME).
  bool waitWelcomed(int n);
  /// SIGTERM and wait: the exit status.
  std::optional<int> stop();
  /// Waits for the box to end by itself (quit, end of input, --exit-after-script).
  std::optional<int> wait();
  /// SIGKILL and wait.
  void kill();
  /// The statistics the box wrote at exit.
  nlohmann::json stats() const;
  std::string out() const { return readFile(out_path_); }
  std::string err() const { return readFile(err_path_); }

 private:
  std::string base_;
  std::string fifo_path_;
  std::string out_path_;
  std::string err_path_;
  std::string stats_path_;
  int fifo_fd_ = -1;
  std::unique_ptr<ChildProcess> child_;
};

/// A raw TCP client of the box (a base station without a bridge).
class RawClient {
 public:
  /// Connects to 127.0.0.1:port, retrying until the box listens.
  explicit RawClient(int port);
  ~RawClient();
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  bool connected() const { return fd_ >= 0; }
  void send(const std::string& bytes);
  /// The next NUL-terminated message (without the NUL); nothing when the stream ended or the
  /// guard time passed.
  std::optional<std::string> next();
  /// Whether the stream ends (EOF) with no further message.
  bool endsHere();

 private:
  bool fill();
  int fd_ = -1;
  std::string buffer_;
  bool eof_ = false;
};

/// The real referee_bridge of `team` connected to 127.0.0.1:port, on the slot's domains,
/// reconnecting fast (100 ms .. 500 ms).
class BridgeProcess {
 public:
  BridgeProcess(const DomainSlot& slot, int team, int port);
  ~BridgeProcess();
  std::string err() const { return readFile(err_path_); }
  std::optional<int> stop();

 private:
  std::string err_path_;
  std::unique_ptr<ChildProcess> child_;
};

/// Collects referee/state on the team domain of `team`.
class RefereeWatch {
 public:
  RefereeWatch(const DomainSlot& slot, int team);
  /// Waits until a sample satisfying `match` arrived after the first `from` samples; returns its
  /// index, or nothing on timeout.
  std::optional<std::size_t> waitFor(const std::function<bool(const msg::RefereeState&)>& match,
                                     std::size_t from = 0);
  /// The samples so far, in arrival order.
  std::vector<msg::RefereeState> samples() const;
  std::size_t count() const;

 private:
  using StateReader = dds::Reader<msg::RefereeState, msg::RefereeStatePubSubType>;
  mutable std::mutex mutex_;
  std::vector<msg::RefereeState> samples_;
  dds::Participant participant_;
  StateReader reader_;
};

}  // namespace omni::test

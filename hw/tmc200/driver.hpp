#pragma once
// The TMC200 driver: initialisation, one SV per control cycle, answer matching, connection
// supervision, kicker timing, odometry and status (TMC200.md "Practice").
//
// The driver never blocks and never reads a clock: every call gets the caller's steady-clock
// time `now`, and all protocol timing (answer timeouts, kick pulses, kick spacing, reconnect
// backoff, status polling) runs on it. That makes it testable in simulated time and lets
// robot_server own its loop. I/O is non-blocking; waitReadable() is the one call that waits
// (on the port, up to a timeout the caller chooses).
//
// Life cycle (DriverState): kDisconnected (port closed; reopened with exponential backoff) →
// kPinging (`SMODE mode` until OK, ping_tries tries of ping_timeout each; then the port is
// closed and reopened after backoff) → kConfiguring (mode, SSEND, per motor SENCO, SVREG,
// SCLIM [, STMCO, STSCO], SMZNM, SP1L 0, stop-and-wait: each sent after the previous answer)
// → kRunning (one SV or kick SP1L per cycle()). Connection lost (more than max_unanswered
// commands in a row without an answer), a board that answers SV inconsistently with the
// configured SSEND level (reinit_after_mismatches times in a row: it was reset and forgot its
// configuration), or GMODE reporting another mode → input flushed, kPinging again (a re-init).
// A port error (closed, hung up, unplugged) → kDisconnected, the error kept in status().
//
// Answers are matched to the FIFO of pending commands in order. An answer that fits a later
// pending command than the oldest one means the older ones lost their answers (counted as
// unanswered). A garbled line (parse error) is taken as the oldest command's answer and
// counted. Pending commands older than their timeout are dropped as unanswered.

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/geometry/pose2.hpp"
#include "core/kinematics/three_wheel.hpp"
#include "tmc200/byte_stream.hpp"
#include "tmc200/codec.hpp"
#include "tmc200/kicker.hpp"
#include "tmc200/line_assembler.hpp"
#include "tmc200/units.hpp"

namespace omni::hw::tmc200 {

using Nanos = std::chrono::nanoseconds;

/// PID gains as SVREG takes them (0..1000 each).
struct PidGains {
  int kp = 25;
  int ki = 120;
  int kd = 0;
};

/// Everything the driver can be told. Defaults are the Attempto robot and the public drivers'
/// practice; fields marked *inferred* follow TMC200.md's unconfirmed points.
struct DriverConfig {
  WheelUnits units = WheelUnits::attempto();
  core::RobotGeometry geometry = core::RobotGeometry::fieldPlayer();
  /// SMODE value of PID velocity control with current limit: 2 (*inferred*, one source
  /// numbers the modes differently).
  int control_mode = 2;
  /// SENCO's `dist` (distance per encoder step); −1 = derived from `units` in micrometres
  /// (*inferred* unit).
  int senco_distance = -1;
  /// SSEND level. 3 = V, C, x, dT (+ TEM, SS from newer firmware): ≈ 60 bytes per answer,
  /// about half of what 57,600 baud carries at 50 cycles/s. Level 5 (adds D, O, BE, UB) takes
  /// 90–100 bytes at speed and up to 129 at full scale, more than the 115 bytes a 20 ms cycle
  /// carries (README "Byte budget"); the battery comes from GADC UB once per poll instead.
  int send_level = 3;
  int ping_tries = 10;
  Nanos ping_timeout = std::chrono::milliseconds(200);
  /// An answer not received this long after its command is lost (TMC200.md: 200 ms).
  Nanos answer_timeout = std::chrono::milliseconds(200);
  /// More than this many commands in a row without an answer = connection lost.
  int max_unanswered = 20;
  /// SV answers inconsistent with send_level in a row before a re-init.
  int reinit_after_mismatches = 3;
  std::array<PidGains, 3> gains{};
  /// SCLIM limits [mA] (RE 30: ≈ 3.5 A continuous; a 2× peak).
  double current_max_ma = 7000.0;
  double current_nominal_ma = 3500.0;
  /// Send STMCO/STSCO at init; off by default (the board's defaults are the documented ones).
  bool send_thermal_config = false;
  SetThermalModel thermal_model{};    ///< motor field ignored (sent for M1..M3)
  SetThermalSwitch thermal_switch{};  ///< motor field ignored
  /// SMZNM watchdog in 10 ms ticks sent at init (0: not sent). 25 = 250 ms (*inferred*
  /// command, one source; a board that answers ERR to it is run without).
  int watchdog_10ms = 25;
  KickerConfig kicker{};
  /// Supply voltage = ticks / supply_ticks_per_volt + supply_offset_v (*inferred*).
  double supply_ticks_per_volt = 23.0;
  double supply_offset_v = 1.5;
  /// Current of 1024 units [A]: 10 A or 5 A by board (*inferred* 10).
  double current_full_scale_a = 10.0;
  /// Status polling: GMODE (reset detection) and, when the feedback lacks them, GADC UB and
  /// GWTEM, every interval (0 disables).
  Nanos status_poll_interval = std::chrono::seconds(1);
  Nanos reconnect_backoff_min = std::chrono::milliseconds(100);
  Nanos reconnect_backoff_max = std::chrono::seconds(2);
  /// An odometry interval longer than this (a gap in the feedback) is integrated over this
  /// long only: speeds measured before a gap say little about the gap.
  Nanos odometry_max_interval = std::chrono::milliseconds(100);
  std::chrono::milliseconds write_timeout{50};
  std::size_t max_line_length = 256;

  /// Throws std::invalid_argument naming the field unless every value is in range.
  void validate() const;
};

enum class DriverState { kDisconnected, kPinging, kConfiguring, kRunning };
/// "disconnected", "pinging", "configuring", "running".
const char* toString(DriverState state);

/// Counters since construction.
struct DriverCounters {
  std::uint64_t commands_sent = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_received = 0;
  std::uint64_t bytes_discarded = 0;   ///< stale input flushed at (re)initialisation
  std::uint64_t lines_received = 0;
  std::uint64_t answers_matched = 0;    ///< answers matched to a pending command
  std::uint64_t feedback_lines = 0;     ///< SV feedback lines among them
  std::uint64_t err_answers = 0;        ///< ERR
  std::uint64_t garbled_lines = 0;      ///< lines that did not parse
  std::uint64_t overlong_lines = 0;     ///< lines dropped for length (garbage without line end)
  std::uint64_t unexpected_answers = 0; ///< parsed answers no pending command expects
  std::uint64_t unanswered = 0;         ///< commands whose answer never came
  std::uint64_t level_mismatches = 0;   ///< SV answers that do not fit the SSEND level
  std::uint64_t reinits = 0;            ///< initialisations after the first
  std::uint64_t init_failures = 0;      ///< ping series or init sequences that failed
  std::uint64_t port_errors = 0;        ///< port lost (closed, hung up, I/O error)
  std::uint64_t open_attempts = 0;
  std::uint64_t nonfinite_setpoints = 0;///< cycles whose wheel speeds had NaN/inf (sent as 0)
  std::uint64_t clipped_setpoints = 0;  ///< cycles with a wheel speed beyond ±1024 units
  std::uint64_t kicks = 0;
  std::uint64_t kicks_rejected = 0;     ///< kick requests during a pulse or the spacing
};

/// What the board last said about its health, and the driver's own state.
struct DriverStatus {
  DriverState state = DriverState::kDisconnected;
  bool port_open = false;
  std::string last_error;                        ///< most recent problem, "" if none yet
  std::optional<double> battery_voltage;         ///< [V], from UB or GADC UB
  std::optional<Eigen::Vector3d> winding_temperatures_c;  ///< from TEM or GWTEM
  std::optional<int> power_stage_errors;         ///< BE bits
  std::optional<int> cutout_flags;               ///< SS bits (bit 2 motor 1 … bit 0 motor 3)
  std::array<bool, 3> thermal_cutout{false, false, false};  ///< decoded SS, motor order
  std::optional<int> board_mode;                 ///< last GMODE answer
  bool watchdog_active = false;                  ///< SMZNM answered OK at the last init
  bool kicker_ready = false;                     ///< running, no pulse, spacing elapsed
  DriverCounters counters;

  /// One word for robot/status: BE in bits 0..15, SS in bits 16..18, bit 24 = not running.
  std::uint32_t boardErrorFlags() const;
};

/// One SV feedback line, decoded.
struct Feedback {
  std::uint64_t sequence = 0;      ///< feedback lines received before this one
  Nanos measured_at{0};            ///< when its SV was sent (the board measures on receipt)
  Nanos received_at{0};
  bool has_velocity = false;
  Eigen::Vector3d wheel_speeds_mps = Eigen::Vector3d::Zero();  ///< V, board channel order
  Eigen::Vector3d robot_velocity = Eigen::Vector3d::Zero();    ///< (ẋ_m, ẏ_m, ω) by (3.3)
  std::optional<Eigen::Vector3d> currents_a;                   ///< C
  std::optional<Eigen::Vector3d> pwm_fraction;                 ///< O / 1024
  core::Pose2 increment;   ///< motion since the previous feedback, robot frame at its start
  Nanos interval{0};       ///< the time that increment covers (0 for the first one)
  FeedbackAnswer raw;
};

/// What one cycle() produced.
struct CycleResult {
  DriverState state = DriverState::kDisconnected;
  bool setpoint_sent = false;            ///< an SV went out this cycle
  std::optional<KickPulse> kick;         ///< a kick pulse started this cycle (SP1L instead of SV)
  int new_feedback = 0;                  ///< feedback lines since the previous cycle()
  core::Pose2 odometry_increment;        ///< their increments composed, robot frame
  Nanos odometry_interval{0};            ///< the time they cover
  std::optional<Feedback> feedback;      ///< the latest feedback (may be from an earlier cycle)
};

/// The TMC200 driver over a byte stream (a SerialPort in deployment and tests).
class Driver {
 public:
  /// Takes the port (opened on the first service()). Throws std::invalid_argument for a null
  /// port or an invalid configuration.
  explicit Driver(std::unique_ptr<ByteStream> port, DriverConfig config = {});
  /// close().
  ~Driver();
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;

  /// One control cycle: service(now), then, when running, the set points as one SV — or, if
  /// kick_strength is 1..128 and the kicker is ready, the kick's SP1L instead (the board keeps
  /// the previous set points). Wheel speeds [m/s] are converted to ±1024 units and clipped;
  /// a set with any NaN/inf component becomes 0 0 0 (counted). kick_strength 0 = no kick;
  /// outside 0..128 throws std::invalid_argument.
  CycleResult cycle(Nanos now, const Eigen::Vector3d& wheel_speeds_mps, int kick_strength = 0);

  /// Reads and matches every waiting answer, expires timeouts, ends a due kick pulse, advances
  /// the initialisation, reopens a lost port when its backoff has passed. Never blocks, never
  /// throws on I/O problems (they go to status()).
  void service(Nanos now);

  /// Waits up to `timeout` (real time) for input on the port. False when nothing came, and at
  /// once when the port is closed (a caller's loop must then wait by other means).
  bool waitReadable(std::chrono::milliseconds timeout);

  /// The earliest time service() has something to do without input: the end of a kick pulse,
  /// an answer timeout, the next status poll or reopen attempt.
  std::optional<Nanos> nextDeadline() const;

  /// Ends a kick pulse (SP1L 0), sends SV 0 0 0 if the port is open, closes the port
  /// (best effort: errors are kept in status()). The driver stays usable: the next service()
  /// reopens the port and initialises again.
  void close();

  DriverState state() const { return status_.state; }
  const DriverStatus& status() const { return status_; }
  const DriverCounters& counters() const { return status_.counters; }
  const std::optional<Feedback>& latestFeedback() const { return latest_; }
  const DriverConfig& config() const { return config_; }
  /// Commands sent and not yet answered.
  std::size_t pendingCommands() const { return pending_.size(); }
  /// The SV set points (units) of the last SV sent.
  const std::array<int, 3>& lastSetpoints() const { return last_setpoints_; }

 private:
  enum class Purpose { kPing, kInit, kOptionalInit, kSetpoint, kKick, kPoll };
  struct Pending {
    Command command;
    AnswerKind expect;
    Purpose purpose;
    Nanos sent_at;
  };

  bool send(const Command& command, Purpose purpose, Nanos now);
  void readInput(Nanos now);
  void handleLine(const std::string& line, Nanos now);
  void handleAnswer(const Pending& p, const Answer& answer, Nanos now);
  void handleFeedback(const Pending& p, const FeedbackAnswer& fb, Nanos now);
  void noteSetpointAnswer(bool consistent, Nanos now);
  void expireTimeouts(Nanos now);
  void advanceInit(Nanos now);
  void pollStatus(Nanos now);
  void tryOpen(Nanos now);
  void startPinging(Nanos now);
  void reinitialize(Nanos now, const std::string& reason);
  void portLost(Nanos now, const std::string& reason);
  void initFailed(Nanos now, const std::string& reason);
  /// Closes the port and forgets pending work; reopening waits for the backoff.
  void disconnect(Nanos now, const std::string& reason);
  void buildInitSequence();
  bool feedbackFitsLevel(const FeedbackAnswer& fb) const;
  void updateKickerReady(Nanos now);

  std::unique_ptr<ByteStream> port_;
  DriverConfig config_;
  LineAssembler assembler_;
  KickTimer kicker_;
  DriverStatus status_;
  std::deque<Pending> pending_;
  std::deque<std::pair<Command, Purpose>> init_queue_;
  int pings_sent_ = 0;
  int consecutive_unanswered_ = 0;
  int consecutive_mismatches_ = 0;
  bool ever_running_ = false;
  Nanos next_open_{std::numeric_limits<Nanos::rep>::min()};
  Nanos backoff_;
  Nanos next_poll_{0};
  std::array<int, 3> last_setpoints_{0, 0, 0};
  std::optional<Feedback> latest_;
  std::optional<Nanos> last_measured_at_;
  std::uint64_t feedback_sequence_ = 0;
  // Odometry since the previous cycle().
  int new_feedback_ = 0;
  core::Pose2 odometry_acc_{};
  Nanos odometry_acc_interval_{0};
};

}  // namespace omni::hw::tmc200

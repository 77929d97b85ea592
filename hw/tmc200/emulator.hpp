#pragma once
// A TMC200 board model: speaks the protocol of codec.hpp, runs three motors, a battery, the
// thermal protection, the SMZNM watchdog and the kicker outputs, with optional seeded faults.
//
// No I/O and no clock: bytes go in through receive(), answers come out of takeOutput(), and
// time moves only by advance(dt), so a test or field_sim decides what "now" is. EmulatorHost
// (emulator_host.hpp) puts it behind a pseudo-terminal.
//
// Behaviour the documents leave open, chosen here (all *inferred*, all in EmulatorConfig):
// power-on state mode 0, SSEND 0, no SENCO (rpm 0: a velocity set point cannot move a motor
// until SENCO), gains 0, current limit full scale, thermal 27 2 16 / 155 50, watchdog off,
// P1 = 0; SV at SSEND 0 is answered OK; any valid command restarts the watchdog and an SV
// ends a watchdog stop, which brakes the motors (duty 0, motor shorted) while a thermal
// cut-out lets them coast (stage off, no current); SMODE accepts the three mode numbers (0, 1, 2); answers end in "\r\n"; D reports encoder steps
// since the previous SV and dT the milliseconds since it. The PID runs at every physics step
// (1 ms default). A line arriving during the ~100 ms after a reset is lost.

#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "tmc200/codec.hpp"
#include "tmc200/line_assembler.hpp"
#include "tmc200/motor_model.hpp"
#include "tmc200/units.hpp"

namespace omni::hw::tmc200 {

/// What an injected wheel model gets each advance() step (set points after the board's own
/// logic: a motor that is off — watchdog, thermal cut-out, unconfigured — has enabled false).
struct WheelHookInput {
  double dt = 0.0;                                  ///< [s]
  int mode = 0;                                     ///< SMODE
  std::array<int, 3> setpoint_units{0, 0, 0};       ///< the SV values as received
  std::array<double, 3> setpoint_mps{0, 0, 0};      ///< mode 2: wheel speed set points [m/s]
  std::array<bool, 3> enabled{false, false, false};
  double supply_v = 0.0;
};
/// What the injected wheel model returns: the wheels' actual state at the end of the step.
struct WheelHookOutput {
  std::array<double, 3> wheel_speed_mps{0, 0, 0};
  std::array<double, 3> motor_current_a{0, 0, 0};
};
/// A wheel model supplied from outside (field_sim's robot dynamics).
using WheelDynamicsHook = std::function<WheelHookOutput(const WheelHookInput&)>;

/// Seeded fault injection. Probabilities are per answer the board would send.
struct FaultConfig {
  std::uint64_t seed = 1;
  double drop_answer = 0.0;    ///< the answer is not sent
  double garble_byte = 0.0;    ///< one byte of the answer is replaced (never by CR/LF)
  double reset = 0.0;          ///< the board reboots instead of answering
  double delay = 0.0;          ///< the answer (and all behind it) waits delay_time
  std::chrono::nanoseconds delay_time = std::chrono::milliseconds(30);
  void validate() const;
};

/// One-shot faults for tests, applied to the next answers in order. kGarbleAnswer writes a
/// byte with the high bit set, as a framing error does, so the damage is always detectable;
/// the random garble_byte fault may write any byte (and can go unnoticed, as on a real line).
enum class Fault { kDropAnswer, kGarbleAnswer, kDelayAnswer };

/// Everything configurable about the board model.
struct EmulatorConfig {
  /// Drive train for m/s ↔ motor speed (the hook and wheelSpeeds()); SENCO sets the rpm scale.
  WheelUnits mechanics = WheelUnits::attempto();
  MotorParameters motor{};
  BatteryParameters battery{};
  double current_full_scale_a = 10.0;  ///< C and SCLIM: 1024 = this (*inferred* 10 A)
  double supply_ticks_per_volt = 23.0; ///< UB ticks = (U − offset) · this (*inferred*)
  double supply_offset_v = 1.5;
  bool report_thermal = true;          ///< TEM and SS in every feedback line (newer firmware)
  /// SMODE numbers of the three modes (*inferred*: one source numbers them differently).
  int mode_pwm = 0;                ///< direct PWM: SV = duty ±1024
  int mode_pwm_limited = 1;        ///< direct PWM with current limit
  int mode_velocity = 2;           ///< PID velocity control with current limit
  int power_on_mode = 0;
  int power_on_send_level = 0;
  std::string line_end = "\r\n";       ///< "\n", "\r\n" or "\n\r" (*inferred*, firmware-dependent)
  std::chrono::nanoseconds reset_silence = std::chrono::milliseconds(100);
  std::chrono::nanoseconds physics_step = std::chrono::milliseconds(1);
  FaultConfig faults{};
  WheelDynamicsHook wheel_hook;        ///< empty: the built-in motor model
  /// The time of an edge on port 1 (the kicker), given the board's clock. Empty: the board's
  /// clock. field_sim's lockstep bridge adds the wall time since the tick began: the board's
  /// clock stands still during a lockstep tick, while the PC times a kick pulse in real time.
  std::function<std::chrono::nanoseconds(std::chrono::nanoseconds)> port_edge_clock;
  /// Throws std::invalid_argument naming the field unless every value is in range.
  void validate() const;
};

/// A kick pulse seen on P1.6, for field_sim's ball.
struct KickEvent {
  std::chrono::nanoseconds start{0};
  std::chrono::nanoseconds duration{0};
  bool high_level = false;   ///< P1.7 set during the pulse (95 %)
};

/// One motor channel as the board sees it.
struct MotorChannel {
  int setpoint = 0;              ///< last SV value
  double speed_units = 0.0;      ///< measured speed, ±1024 = SENCO rpm
  double wheel_speed_mps = 0.0;
  double current_a = 0.0;
  double pwm = 0.0;              ///< effective duty [−1, 1]
  double temperature_c = 27.0;
  bool thermal_cutout = false;
  bool enabled = false;          ///< driven this step (not off, not cut out, configured)
  double external_torque = 0.0;  ///< test/field load at the motor shaft [N·m]
};

/// Counters of the board model.
struct EmulatorCounters {
  std::uint64_t lines_received = 0;
  std::uint64_t lines_ignored = 0;   ///< arrived while rebooting
  std::uint64_t commands = 0;        ///< lines that parsed as commands
  std::uint64_t err_answers = 0;
  std::uint64_t answers_sent = 0;
  std::uint64_t answers_dropped = 0;
  std::uint64_t answers_garbled = 0;
  std::uint64_t answers_delayed = 0;
  std::uint64_t resets = 0;
  std::uint64_t watchdog_trips = 0;
  std::uint64_t setpoints = 0;       ///< SV commands
};

/// The TMC200 board model.
class Tmc200Emulator {
 public:
  /// Validates the configuration; starts at power-on state, time 0.
  explicit Tmc200Emulator(EmulatorConfig config = {});

  /// Bytes from the serial line; complete lines are handled at the current time.
  void receive(std::string_view bytes);
  /// Handles one command line (without line end) at the current time.
  void receiveLine(std::string_view line);
  /// Advances the model by dt (in physics_step substeps) and releases delayed answers.
  void advance(std::chrono::nanoseconds dt);
  /// Answer bytes ready to go out on the line, oldest first; taken bytes are gone.
  std::string takeOutput();
  /// Reboots now (as SRESET TMC or the reset fault): power-on state, silent for reset_silence.
  void reset();
  /// Queues a one-shot fault for the next answer (after the ones already queued).
  void injectFault(Fault fault) { forced_faults_.push_back(fault); }
  /// External torque at motor i's shaft (0..2) [N·m], positive accelerating forward.
  void setExternalTorque(int motor, double torque_nm);
  /// BE bits to report (power stage errors).
  void setPowerStageErrors(int bits) { power_stage_errors_ = bits; }
  /// Kick pulses completed since the last call.
  std::vector<KickEvent> takeKickEvents();

  std::chrono::nanoseconds now() const { return now_; }
  const std::array<MotorChannel, 3>& motors() const { return channels_; }
  std::array<double, 3> wheelSpeeds() const;
  int mode() const { return mode_; }
  int sendLevel() const { return send_level_; }
  bool configured() const;                ///< every motor has a SENCO rpm
  bool rebooting() const { return now_ < silent_until_; }
  bool watchdogStopped() const { return watchdog_stopped_; }
  int watchdogTicks() const { return watchdog_ticks_; }
  int port1() const { return port1_; }
  double batteryVoltage() const { return battery_.voltage(); }
  double batteryCharge() const { return battery_.charge(); }
  const EmulatorCounters& counters() const { return counters_; }
  /// The last command lines received (at most 256), for tests.
  const std::deque<std::string>& receivedLines() const { return received_lines_; }
  const EmulatorConfig& config() const { return config_; }

 private:
  struct MotorConfig {
    SetEncoder encoder{};
    SetVelocityGains gains{};
    SetCurrentLimits limits{};
    SetThermalModel thermal{};
    SetThermalSwitch thermal_switch{};
  };
  struct Outgoing {
    std::chrono::nanoseconds release;
    std::string bytes;
  };

  void powerOn();
  void execute(const Command& command);
  void answer(const Answer& answer);
  FeedbackAnswer feedback();
  void physicsStep(double dt);
  void setPort1(int value);
  double speedUnitsPerRadPerS(int motor) const;

  EmulatorConfig config_;
  std::mt19937_64 rng_;
  LineAssembler lines_{256};
  Battery battery_;
  std::array<DcMotor, 3> motors_;
  std::array<VelocityPid, 3> pids_;
  std::array<WindingThermal, 3> thermal_;
  std::array<MotorChannel, 3> channels_{};
  std::array<MotorConfig, 3> motor_config_{};
  std::array<double, 3> encoder_steps_{0, 0, 0};
  std::chrono::nanoseconds now_{0};
  std::chrono::nanoseconds silent_until_{0};
  std::chrono::nanoseconds last_command_{0};
  std::optional<std::chrono::nanoseconds> last_setpoint_;
  int mode_ = 0;
  int send_level_ = 0;
  int watchdog_ticks_ = 0;
  bool watchdog_stopped_ = false;
  int port1_ = 0;
  std::optional<std::chrono::nanoseconds> kick_start_;
  bool kick_high_ = false;
  int counter_ = 0;
  int power_stage_errors_ = 0;
  std::deque<Outgoing> outbox_;
  std::deque<Fault> forced_faults_;
  std::vector<KickEvent> kick_events_;
  std::deque<std::string> received_lines_;
  EmulatorCounters counters_;
};

}  // namespace omni::hw::tmc200

#pragma once
// The TMC200 serial protocol as pure functions: typed commands <-> command lines, typed answers
// <-> answer lines (/work/shared/reference/TMC200.md; hw/tmc200/README.md lists every choice).
//
// Both directions live here so the driver and the emulator share one definition: the driver
// encodes commands and parses answers, the emulator parses commands and encodes answers.
// Parsing never throws and never reads out of bounds: any byte sequence yields either a value
// or a ParseError (tests/fuzz holds the libFuzzer target). Only the standard library is used,
// so the fuzzer can compile this file with clang++ on its own.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace omni::hw::tmc200 {

/// ±kSpeedFullScale is the maximum motor speed set with SENCO (the unit of SV and of V).
inline constexpr int kSpeedFullScale = 1024;
/// Motor numbers of the per-motor commands (`M1`..`M3`).
inline constexpr int kMotorCount = 3;

// ---- commands (PC -> board) -------------------------------------------------------------

/// `SMODE m`: operating mode (2 = PID velocity control with current limit; see DriverConfig).
struct SetMode { int mode = 0; };
/// `GMODE`: query the operating mode; answered by `MODE m`.
struct GetMode {};
/// `SSEND s`: how much the SV answer reports, 0..5.
struct SetSendLevel { int level = 0; };
/// `SV v1 v2 v3`: velocity set points of the three motors, each in ±1024.
struct SetVelocity { std::array<int, 3> setpoints{0, 0, 0}; };
/// `SENCO Mi imp2 rpm dist`: 2 × encoder pulses per motor revolution, maximum motor rpm and
/// distance per encoder step of motor i.
struct SetEncoder { int motor = 1; int pulses2 = 0; int max_rpm = 0; int distance_per_step = 0; };
/// `GENCO Mi`: query motor i's encoder setup; answered by `ENCO Mi imp2 rpm dist`.
struct GetEncoder { int motor = 1; };
/// `SVREG Mi kp ki kd`: PID gains of motor i, each 0..1000.
struct SetVelocityGains { int motor = 1; int kp = 0; int ki = 0; int kd = 0; };
/// `GVREG Mi`: query motor i's PID gains; answered by `VREG Mi kp ki kd`.
struct GetVelocityGains { int motor = 1; };
/// `SCLIM Mi cmax cnom`: current limits of motor i, raw = mA / 10000 · 1024 (0..1024).
struct SetCurrentLimits { int motor = 1; int max_raw = 0; int nominal_raw = 0; };
/// `STMCO Mi tw ktn ktz`: thermal model parameters of motor i, each 1..100.
struct SetThermalModel { int motor = 1; int tw = 27; int ktn = 2; int ktz = 16; };
/// `STSCO Mi out in`: thermal switch-off of motor i above `out` °C, back on below `in` °C.
struct SetThermalSwitch { int motor = 1; int off_above_c = 155; int on_below_c = 50; };
/// `GADC UB`: query the supply voltage in ADC ticks; answered by `ADC UB ticks`.
struct GetSupplyVoltage {};
/// `GWTEM`: query the modelled winding temperatures; answered by `WTEM t1 t2 t3`.
struct GetWindingTemperatures {};
/// `SP1L v`: digital outputs P1.6 (bit 0) and P1.7 (bit 1), v = 0..3; fires the kicker.
struct SetPort1 { int value = 0; };
/// `SMZNM t`: watchdog, all motors off after t × 10 ms without a command (0 = off). Known
/// from one source only (inferred).
struct SetWatchdog { int ticks_10ms = 0; };
/// `SRESET TMC`: reboot the board; no answer.
struct ResetBoard {};

/// Every command of the protocol.
using Command = std::variant<SetMode, GetMode, SetSendLevel, SetVelocity, SetEncoder, GetEncoder,
                             SetVelocityGains, GetVelocityGains, SetCurrentLimits, SetThermalModel,
                             SetThermalSwitch, GetSupplyVoltage, GetWindingTemperatures, SetPort1,
                             SetWatchdog, ResetBoard>;

// ---- answers (board -> PC) --------------------------------------------------------------

/// `OK`: a set command was accepted.
struct OkAnswer {};
/// `ERR`: unknown or malformed command.
struct ErrAnswer {};
/// `MODE m`.
struct ModeAnswer { int mode = 0; };
/// `ENCO Mi imp2 rpm dist`.
struct EncoderAnswer { int motor = 1; int pulses2 = 0; int max_rpm = 0; int distance_per_step = 0; };
/// `VREG Mi kp ki kd`.
struct GainsAnswer { int motor = 1; int kp = 0; int ki = 0; int kd = 0; };
/// `ADC UB ticks`.
struct SupplyAnswer { int ticks = 0; };
/// `WTEM t1 t2 t3` [°C].
struct TemperatureAnswer { std::array<int, 3> celsius{0, 0, 0}; };

/// The SV feedback line: tab-separated groups `KEY v ...`, found by key (their order beyond V,
/// C is inferred). A group absent from the line is empty here.
struct FeedbackAnswer {
  std::optional<std::array<int, 3>> velocity;      ///< `V`: ±1024 = max rpm (SSEND ≥ 1)
  std::optional<std::array<int, 3>> current;       ///< `C`: 1024 = board full scale (≥ 2)
  std::optional<int> counter;                      ///< `x`: message counter 0..255 (≥ 3)
  std::optional<int> cycle_time;                   ///< `dT`: board cycle time, ms inferred (≥ 3)
  std::vector<int> distance;                       ///< `D`: level-4 values, encoder steps inferred
  std::optional<std::array<int, 3>> pwm;           ///< `O`: 1024 = 100 % (≥ 5)
  std::optional<int> power_stage_errors;           ///< `BE`: error bits (≥ 5)
  std::optional<int> supply_ticks;                 ///< `UB`: supply in ADC ticks (≥ 5)
  std::optional<std::array<int, 3>> temperature;   ///< `TEM`: winding °C (newer firmware)
  std::optional<int> cutout_flags;                 ///< `SS`: bit 2 motor 1 … bit 0 motor 3
  int unknown_groups = 0;  ///< groups with a well-formed but unknown key, skipped (lenient)
};

/// Every answer line of the protocol.
using Answer = std::variant<OkAnswer, ErrAnswer, ModeAnswer, EncoderAnswer, GainsAnswer,
                            SupplyAnswer, TemperatureAnswer, FeedbackAnswer>;

/// Why a line could not be parsed. `message` is short and names the offending part.
struct ParseError { std::string message; };

/// A parsed value or the reason it is not one.
template <class T>
using ParseResult = std::variant<T, ParseError>;

/// The kind of answer a command gets, for matching answers to pending commands.
enum class AnswerKind { kNone, kOk, kFeedback, kMode, kEncoder, kGains, kSupply, kTemperature };

// ---- functions --------------------------------------------------------------------------

/// The command line, terminated by `\n`. Throws std::invalid_argument naming the field when a
/// value is outside the protocol's range (motor 1..3, SV ±1024, SSEND 0..5, gains 0..1000,
/// SCLIM 0..1024, STMCO 1..100, STSCO 0..255 with in < out, SP1L 0..3, SMZNM 0..65535,
/// SMODE 0..9): the driver builds commands, so a bad value is a programming error there.
std::string encodeCommand(const Command& command);

/// Parses one command line (as the board would): keyword and exact argument count, ranges as
/// for encodeCommand. Trailing spaces, tabs and CR are accepted.
ParseResult<Command> parseCommand(std::string_view line);

/// The answer line without a line ending (the emulator appends its configured one).
/// Feedback groups come out in the protocol's order V, C, x, dT, D, O, BE, UB, TEM, SS,
/// tab-separated; absent groups are left out.
std::string encodeAnswer(const Answer& answer);

/// Parses one answer line leniently: leading/trailing spaces, tabs and CR are ignored, groups
/// and values may be separated by any run of spaces and tabs, feedback groups are found by
/// key in any order, and unknown feedback keys are skipped. Non-printable bytes, non-integer
/// values, integers outside ±100000 (the fixed-scale groups V, C, O: ±4096), wrong value
/// counts and duplicated keys yield a ParseError.
ParseResult<Answer> parseAnswer(std::string_view line);

/// The answer the board gives to a command (SRESET: none). SV gets kFeedback, though a board
/// at SSEND 0 answers it with OK (the driver accepts both).
AnswerKind expectedAnswer(const Command& command);

/// The kind of a parsed answer (ERR: kNone, since ERR can answer any command).
AnswerKind kindOf(const Answer& answer);

/// The command's keyword (`SV`, `SENCO`, …), for messages and counters.
std::string_view keywordOf(const Command& command);

}  // namespace omni::hw::tmc200

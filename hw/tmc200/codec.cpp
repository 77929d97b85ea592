#include "tmc200/codec.hpp"

#include <charconv>
#include <stdexcept>
#include <system_error>
#include <type_traits>

namespace omni::hw::tmc200 {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

// Integers in answers beyond this are line noise, not values the board produces.
constexpr long kMaxAnswerMagnitude = 100000;
// V, C and O are fixed-scale (±1024); four times that catches garbled digits.
constexpr long kMaxScaledMagnitude = 4 * kSpeedFullScale;
constexpr std::size_t kMaxTokens = 64;

bool isBlank(char c) { return c == ' ' || c == '\t'; }
bool isLineNoise(char c) { return isBlank(c) || c == '\r' || c == '\n'; }
bool isLetter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isLineNoise(s.front())) s.remove_prefix(1);
  while (!s.empty() && isLineNoise(s.back())) s.remove_suffix(1);
  return s;
}

// Splits a trimmed line at runs of spaces/tabs. Fails on bytes outside printable ASCII (a
// garbled byte) and on absurdly many tokens.
std::optional<std::vector<std::string_view>> tokenize(std::string_view line, std::string& error) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (isBlank(c)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < line.size() && !isBlank(line[j])) {
      const auto u = static_cast<unsigned char>(line[j]);
      if (u < 0x20 || u > 0x7e) {
        error = "non-printable byte " + std::to_string(u) + " at column " + std::to_string(j);
        return std::nullopt;
      }
      ++j;
    }
    if (tokens.size() == kMaxTokens) {
      error = "more than " + std::to_string(kMaxTokens) + " tokens";
      return std::nullopt;
    }
    tokens.push_back(line.substr(i, j - i));
    i = j;
  }
  return tokens;
}

// A decimal integer with optional sign, nothing else; bounded magnitude.
std::optional<int> toInt(std::string_view token, long max_magnitude = kMaxAnswerMagnitude) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.size() > 12) return std::nullopt;
  long value = 0;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  if (value > max_magnitude || value < -max_magnitude) return std::nullopt;
  return static_cast<int>(value);
}

bool isIntegerToken(std::string_view token) {
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) token.remove_prefix(1);
  if (token.empty()) return false;
  for (char c : token) {
    if (!isDigit(c)) return false;
  }
  return true;
}

bool isKeyToken(std::string_view token) {
  if (token.empty() || !isLetter(token.front())) return false;
  for (char c : token) {
    if (!isLetter(c) && !isDigit(c)) return false;
  }
  return true;
}

// `M1`..`M3` (commands). Answers also accept a bare `1`..`3` (lenient).
std::optional<int> toMotor(std::string_view token, bool allow_bare) {
  if (token.size() == 2 && token[0] == 'M' && token[1] >= '1' && token[1] <= '3') {
    return token[1] - '0';
  }
  if (allow_bare && token.size() == 1 && token[0] >= '1' && token[0] <= '3') return token[0] - '0';
  return std::nullopt;
}

std::string rangeError(const char* field, long lo, long hi, long value) {
  return std::string(field) + " must be in " + std::to_string(lo) + ".." + std::to_string(hi) +
         ", got " + std::to_string(value);
}

// ---- validation shared by encodeCommand and parseCommand ---------------------------------

struct Check {
  std::string error;
  void range(const char* field, long value, long lo, long hi) {
    if (error.empty() && (value < lo || value > hi)) error = rangeError(field, lo, hi, value);
  }
};

std::string validate(const Command& command) {
  Check c;
  std::visit(Overloaded{
                 [&](const SetMode& m) { c.range("SMODE mode", m.mode, 0, 9); },
                 [&](const GetMode&) {},
                 [&](const SetSendLevel& m) { c.range("SSEND level", m.level, 0, 5); },
                 [&](const SetVelocity& m) {
                   for (int v : m.setpoints) c.range("SV set point", v, -kSpeedFullScale, kSpeedFullScale);
                 },
                 [&](const SetEncoder& m) {
                   c.range("SENCO motor", m.motor, 1, kMotorCount);
                   c.range("SENCO imp2", m.pulses2, 1, 65535);
                   c.range("SENCO rpm", m.max_rpm, 1, 65535);
                   c.range("SENCO dist", m.distance_per_step, 0, 65535);
                 },
                 [&](const GetEncoder& m) { c.range("GENCO motor", m.motor, 1, kMotorCount); },
                 [&](const SetVelocityGains& m) {
                   c.range("SVREG motor", m.motor, 1, kMotorCount);
                   c.range("SVREG kp", m.kp, 0, 1000);
                   c.range("SVREG ki", m.ki, 0, 1000);
                   c.range("SVREG kd", m.kd, 0, 1000);
                 },
                 [&](const GetVelocityGains& m) { c.range("GVREG motor", m.motor, 1, kMotorCount); },
                 [&](const SetCurrentLimits& m) {
                   c.range("SCLIM motor", m.motor, 1, kMotorCount);
                   c.range("SCLIM cmax", m.max_raw, 0, kSpeedFullScale);
                   c.range("SCLIM cnom", m.nominal_raw, 0, m.max_raw);
                 },
                 [&](const SetThermalModel& m) {
                   c.range("STMCO motor", m.motor, 1, kMotorCount);
                   c.range("STMCO tw", m.tw, 1, 100);
                   c.range("STMCO ktn", m.ktn, 1, 100);
                   c.range("STMCO ktz", m.ktz, 1, 100);
                 },
                 [&](const SetThermalSwitch& m) {
                   c.range("STSCO motor", m.motor, 1, kMotorCount);
                   c.range("STSCO out", m.off_above_c, 1, 255);
                   c.range("STSCO in", m.on_below_c, 0, m.off_above_c - 1);
                 },
                 [&](const GetSupplyVoltage&) {},
                 [&](const GetWindingTemperatures&) {},
                 [&](const SetPort1& m) { c.range("SP1L value", m.value, 0, 3); },
                 [&](const SetWatchdog& m) { c.range("SMZNM ticks", m.ticks_10ms, 0, 65535); },
                 [&](const ResetBoard&) {},
             },
             command);
  return c.error;
}

std::string motorToken(int motor) { return "M" + std::to_string(motor); }

template <class... Ints>
std::string join(std::string_view keyword, Ints... values) {
  std::string out(keyword);
  ((out += ' ', out += std::to_string(values)), ...);
  return out;
}

// ---- command parsing ---------------------------------------------------------------------

struct ArgReader {
  const std::vector<std::string_view>& tokens;
  std::size_t next = 1;
  std::string error;

  int integer() {
    if (!error.empty()) return 0;
    if (next >= tokens.size()) {
      error = "missing argument " + std::to_string(next);
      return 0;
    }
    const auto v = toInt(tokens[next], 1000000);
    if (!v) error = "argument " + std::to_string(next) + " is not an integer";
    ++next;
    return v.value_or(0);
  }
  int motor() {
    if (!error.empty()) return 0;
    if (next >= tokens.size()) {
      error = "missing motor (M1..M3)";
      return 0;
    }
    const auto m = toMotor(tokens[next], false);
    if (!m) error = "argument " + std::to_string(next) + " is not M1..M3";
    ++next;
    return m.value_or(0);
  }
  void word(std::string_view expected) {
    if (!error.empty()) return;
    if (next >= tokens.size() || tokens[next] != expected) {
      error = "expected '" + std::string(expected) + "'";
    }
    ++next;
  }
  bool finished() {
    if (error.empty() && next != tokens.size()) error = "too many arguments";
    return error.empty();
  }
};

ParseResult<Command> finish(ArgReader& r, Command command) {
  if (!r.finished()) return ParseError{r.error};
  std::string range = validate(command);
  if (!range.empty()) return ParseError{range};
  return command;
}

// ---- answer parsing ----------------------------------------------------------------------

struct Group {
  std::string_view key;
  std::vector<std::string_view> values;
};

std::optional<std::array<int, 3>> triple(const Group& g, long max_magnitude, std::string& error) {
  if (g.values.size() != 3) {
    error = "group " + std::string(g.key) + " needs 3 values, has " + std::to_string(g.values.size());
    return std::nullopt;
  }
  std::array<int, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = toInt(g.values[i], max_magnitude);
    if (!v) {
      error = "group " + std::string(g.key) + " value out of range";
      return std::nullopt;
    }
    out[i] = *v;
  }
  return out;
}

std::optional<int> single(const Group& g, long lo, long hi, std::string& error) {
  if (g.values.size() != 1) {
    error = "group " + std::string(g.key) + " needs 1 value, has " + std::to_string(g.values.size());
    return std::nullopt;
  }
  const auto v = toInt(g.values[0]);
  if (!v || *v < lo || *v > hi) {
    error = "group " + std::string(g.key) + " value out of range";
    return std::nullopt;
  }
  return v;
}

ParseResult<Answer> parseFeedback(const std::vector<std::string_view>& tokens) {
  std::vector<Group> groups;
  for (std::string_view t : tokens) {
    if (isIntegerToken(t)) {
      if (groups.empty()) return ParseError{"feedback starts with a value, not a key"};
      if (groups.back().values.size() >= 16) return ParseError{"too many values in a group"};
      groups.back().values.push_back(t);
    } else if (isKeyToken(t)) {
      groups.push_back(Group{t, {}});
    } else {
      return ParseError{"token '" + std::string(t.substr(0, 16)) + "' is neither key nor integer"};
    }
  }
  FeedbackAnswer fb;
  int known = 0;
  std::string error;
  std::vector<std::string_view> seen;
  for (const Group& g : groups) {
    for (std::string_view s : seen) {
      if (s == g.key) return ParseError{"duplicated group " + std::string(g.key.substr(0, 16))};
    }
    seen.push_back(g.key);
    bool ok = true;
    const auto set3 = [&](std::optional<std::array<int, 3>>& field, long bound) {
      field = triple(g, bound, error);
      ok = field.has_value();
    };
    const auto set1 = [&](std::optional<int>& field, long lo, long hi) {
      field = single(g, lo, hi, error);
      ok = field.has_value();
    };
    if (g.key == "V") {
      set3(fb.velocity, kMaxScaledMagnitude);
    } else if (g.key == "C") {
      set3(fb.current, kMaxScaledMagnitude);
    } else if (g.key == "x") {
      set1(fb.counter, 0, 255);
    } else if (g.key == "dT") {
      set1(fb.cycle_time, 0, kMaxAnswerMagnitude);
    } else if (g.key == "D") {
      if (g.values.empty() || g.values.size() > 8) {
        error = "group D needs 1..8 values";
        ok = false;
      }
      for (std::string_view v : g.values) {
        const auto d = toInt(v);
        if (!d) {
          error = "group D value out of range";
          ok = false;
          break;
        }
        fb.distance.push_back(*d);
      }
    } else if (g.key == "O") {
      set3(fb.pwm, kMaxScaledMagnitude);
    } else if (g.key == "BE") {
      set1(fb.power_stage_errors, 0, 65535);
    } else if (g.key == "UB") {
      set1(fb.supply_ticks, 0, kMaxAnswerMagnitude);
    } else if (g.key == "TEM") {
      set3(fb.temperature, 1000);
    } else if (g.key == "SS") {
      set1(fb.cutout_flags, 0, 7);
    } else {
      ++fb.unknown_groups;
      continue;
    }
    if (!ok) return ParseError{error};
    ++known;
  }
  if (known == 0) return ParseError{"no known answer keyword or feedback group"};
  return Answer{fb};
}

std::string feedbackLine(const FeedbackAnswer& fb) {
  std::string out;
  const auto group = [&](std::string_view key, const auto& values) {
    if (!out.empty()) out += '\t';
    out += key;
    for (int v : values) {
      out += ' ';
      out += std::to_string(v);
    }
  };
  const auto one = [&](std::string_view key, const std::optional<int>& v) {
    if (v) group(key, std::array<int, 1>{*v});
  };
  const auto three = [&](std::string_view key, const std::optional<std::array<int, 3>>& v) {
    if (v) group(key, *v);
  };
  three("V", fb.velocity);
  three("C", fb.current);
  one("x", fb.counter);
  one("dT", fb.cycle_time);
  if (!fb.distance.empty()) group("D", fb.distance);
  three("O", fb.pwm);
  one("BE", fb.power_stage_errors);
  one("UB", fb.supply_ticks);
  three("TEM", fb.temperature);
  one("SS", fb.cutout_flags);
  return out;
}

}  // namespace

std::string encodeCommand(const Command& command) {
  const std::string error = validate(command);
  if (!error.empty()) throw std::invalid_argument("tmc200 command: " + error);
  std::string line = std::visit(
      Overloaded{
          [](const SetMode& m) { return join("SMODE", m.mode); },
          [](const GetMode&) { return std::string("GMODE"); },
          [](const SetSendLevel& m) { return join("SSEND", m.level); },
          [](const SetVelocity& m) {
            return join("SV", m.setpoints[0], m.setpoints[1], m.setpoints[2]);
          },
          [](const SetEncoder& m) {
            return "SENCO " + motorToken(m.motor) +
                   join("", m.pulses2, m.max_rpm, m.distance_per_step);
          },
          [](const GetEncoder& m) { return "GENCO " + motorToken(m.motor); },
          [](const SetVelocityGains& m) {
            return "SVREG " + motorToken(m.motor) + join("", m.kp, m.ki, m.kd);
          },
          [](const GetVelocityGains& m) { return "GVREG " + motorToken(m.motor); },
          [](const SetCurrentLimits& m) {
            return "SCLIM " + motorToken(m.motor) + join("", m.max_raw, m.nominal_raw);
          },
          [](const SetThermalModel& m) {
            return "STMCO " + motorToken(m.motor) + join("", m.tw, m.ktn, m.ktz);
          },
          [](const SetThermalSwitch& m) {
            return "STSCO " + motorToken(m.motor) + join("", m.off_above_c, m.on_below_c);
          },
          [](const GetSupplyVoltage&) { return std::string("GADC UB"); },
          [](const GetWindingTemperatures&) { return std::string("GWTEM"); },
          [](const SetPort1& m) { return join("SP1L", m.value); },
          [](const SetWatchdog& m) { return join("SMZNM", m.ticks_10ms); },
          [](const ResetBoard&) { return std::string("SRESET TMC"); },
      },
      command);
  line += '\n';
  return line;
}

ParseResult<Command> parseCommand(std::string_view line) {
  std::string error;
  const auto tokens = tokenize(trim(line), error);
  if (!tokens) return ParseError{error};
  if (tokens->empty()) return ParseError{"empty line"};
  const std::string_view kw = (*tokens)[0];
  ArgReader r{*tokens, 1, {}};
  if (kw == "SMODE") {
    const int m = r.integer();
    return finish(r, SetMode{m});
  }
  if (kw == "GMODE") return finish(r, GetMode{});
  if (kw == "SSEND") {
    const int s = r.integer();
    return finish(r, SetSendLevel{s});
  }
  if (kw == "SV") {
    SetVelocity c;
    for (int& v : c.setpoints) v = r.integer();
    return finish(r, c);
  }
  if (kw == "SENCO") {
    SetEncoder c;
    c.motor = r.motor();
    c.pulses2 = r.integer();
    c.max_rpm = r.integer();
    c.distance_per_step = r.integer();
    return finish(r, c);
  }
  if (kw == "GENCO") {
    const int m = r.motor();
    return finish(r, GetEncoder{m});
  }
  if (kw == "SVREG") {
    SetVelocityGains c;
    c.motor = r.motor();
    c.kp = r.integer();
    c.ki = r.integer();
    c.kd = r.integer();
    return finish(r, c);
  }
  if (kw == "GVREG") {
    const int m = r.motor();
    return finish(r, GetVelocityGains{m});
  }
  if (kw == "SCLIM") {
    SetCurrentLimits c;
    c.motor = r.motor();
    c.max_raw = r.integer();
    c.nominal_raw = r.integer();
    return finish(r, c);
  }
  if (kw == "STMCO") {
    SetThermalModel c;
    c.motor = r.motor();
    c.tw = r.integer();
    c.ktn = r.integer();
    c.ktz = r.integer();
    return finish(r, c);
  }
  if (kw == "STSCO") {
    SetThermalSwitch c;
    c.motor = r.motor();
    c.off_above_c = r.integer();
    c.on_below_c = r.integer();
    return finish(r, c);
  }
  if (kw == "GADC") {
    r.word("UB");
    return finish(r, GetSupplyVoltage{});
  }
  if (kw == "GWTEM") return finish(r, GetWindingTemperatures{});
  if (kw == "SP1L") {
    const int v = r.integer();
    return finish(r, SetPort1{v});
  }
  if (kw == "SMZNM") {
    const int t = r.integer();
    return finish(r, SetWatchdog{t});
  }
  if (kw == "SRESET") {
    r.word("TMC");
    return finish(r, ResetBoard{});
  }
  return ParseError{"unknown command '" + std::string(kw.substr(0, 16)) + "'"};
}

std::string encodeAnswer(const Answer& answer) {
  return std::visit(
      Overloaded{
          [](const OkAnswer&) { return std::string("OK"); },
          [](const ErrAnswer&) { return std::string("ERR"); },
          [](const ModeAnswer& a) { return join("MODE", a.mode); },
          [](const EncoderAnswer& a) {
            return "ENCO " + motorToken(a.motor) + join("", a.pulses2, a.max_rpm, a.distance_per_step);
          },
          [](const GainsAnswer& a) { return "VREG " + motorToken(a.motor) + join("", a.kp, a.ki, a.kd); },
          [](const SupplyAnswer& a) { return join("ADC UB", a.ticks); },
          [](const TemperatureAnswer& a) {
            return join("WTEM", a.celsius[0], a.celsius[1], a.celsius[2]);
          },
          [](const FeedbackAnswer& a) { return feedbackLine(a); },
      },
      answer);
}

ParseResult<Answer> parseAnswer(std::string_view line) {
  std::string error;
  const auto tokens = tokenize(trim(line), error);
  if (!tokens) return ParseError{error};
  if (tokens->empty()) return ParseError{"empty line"};
  const auto& t = *tokens;
  const std::string_view kw = t[0];
  const auto ints = [&](std::size_t first, std::size_t count) -> std::optional<std::vector<int>> {
    if (t.size() != first + count) return std::nullopt;
    std::vector<int> out;
    for (std::size_t i = first; i < t.size(); ++i) {
      const auto v = toInt(t[i]);
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    return out;
  };
  if (kw == "OK") {
    if (t.size() != 1) return ParseError{"OK with arguments"};
    return Answer{OkAnswer{}};
  }
  if (kw == "ERR") {
    if (t.size() != 1) return ParseError{"ERR with arguments"};
    return Answer{ErrAnswer{}};
  }
  if (kw == "MODE") {
    const auto v = ints(1, 1);
    if (!v || (*v)[0] < 0 || (*v)[0] > 9) return ParseError{"MODE needs one mode 0..9"};
    return Answer{ModeAnswer{(*v)[0]}};
  }
  if (kw == "ENCO" || kw == "VREG") {
    const int motor = t.size() >= 2 ? toMotor(t[1], true).value_or(0) : 0;
    const auto v = ints(2, 3);
    if (motor == 0 || !v) return ParseError{std::string(kw) + " needs Mi and three integers"};
    if (kw == "ENCO") return Answer{EncoderAnswer{motor, (*v)[0], (*v)[1], (*v)[2]}};
    return Answer{GainsAnswer{motor, (*v)[0], (*v)[1], (*v)[2]}};
  }
  if (kw == "ADC") {
    const auto v = ints(2, 1);
    if (t.size() < 2 || t[1] != "UB" || !v || (*v)[0] < 0) return ParseError{"ADC needs 'UB ticks'"};
    return Answer{SupplyAnswer{(*v)[0]}};
  }
  if (kw == "WTEM") {
    const auto v = ints(1, 3);
    if (!v) return ParseError{"WTEM needs three integers"};
    return Answer{TemperatureAnswer{{(*v)[0], (*v)[1], (*v)[2]}}};
  }
  return parseFeedback(t);
}

AnswerKind expectedAnswer(const Command& command) {
  return std::visit(Overloaded{
                        [](const GetMode&) { return AnswerKind::kMode; },
                        [](const SetVelocity&) { return AnswerKind::kFeedback; },
                        [](const GetEncoder&) { return AnswerKind::kEncoder; },
                        [](const GetVelocityGains&) { return AnswerKind::kGains; },
                        [](const GetSupplyVoltage&) { return AnswerKind::kSupply; },
                        [](const GetWindingTemperatures&) { return AnswerKind::kTemperature; },
                        [](const ResetBoard&) { return AnswerKind::kNone; },
                        [](const auto&) { return AnswerKind::kOk; },
                    },
                    command);
}

AnswerKind kindOf(const Answer& answer) {
  return std::visit(Overloaded{
                        [](const OkAnswer&) { return AnswerKind::kOk; },
                        [](const ErrAnswer&) { return AnswerKind::kNone; },
                        [](const ModeAnswer&) { return AnswerKind::kMode; },
                        [](const EncoderAnswer&) { return AnswerKind::kEncoder; },
                        [](const GainsAnswer&) { return AnswerKind::kGains; },
                        [](const SupplyAnswer&) { return AnswerKind::kSupply; },
                        [](const TemperatureAnswer&) { return AnswerKind::kTemperature; },
                        [](const FeedbackAnswer&) { return AnswerKind::kFeedback; },
                    },
                    answer);
}

std::string_view keywordOf(const Command& command) {
  static constexpr std::string_view kNames[] = {
      "SMODE", "GMODE", "SSEND", "SV",    "SENCO", "GENCO", "SVREG", "GVREG",
      "SCLIM", "STMCO", "STSCO", "GADC",  "GWTEM", "SP1L",  "SMZNM", "SRESET"};
  static_assert(std::size(kNames) == std::variant_size_v<Command>);
  return kNames[command.index()];
}

}  // namespace omni::hw::tmc200

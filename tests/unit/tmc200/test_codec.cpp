// The TMC200 codec: the exact command lines of TMC200.md, round trips through the emulator's
// parser, and lenient parsing of every answer form.

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

#include "tmc200/codec.hpp"

namespace omni::hw::tmc200 {
namespace {

template <class T>
T expectAnswer(std::string_view line) {
  ParseResult<Answer> r = parseAnswer(line);
  if (auto* e = std::get_if<ParseError>(&r)) {
    ADD_FAILURE() << "'" << line << "' did not parse: " << e->message;
    return T{};
  }
  const Answer& a = std::get<Answer>(r);
  if (!std::holds_alternative<T>(a)) {
    ADD_FAILURE() << "'" << line << "' parsed as another answer (index " << a.index() << ")";
    return T{};
  }
  return std::get<T>(a);
}

bool isParseError(std::string_view line) {
  return std::holds_alternative<ParseError>(parseAnswer(line));
}

TEST(Tmc200Codec, EncodesEveryCommandAsTheDocumentedLine) {
  EXPECT_EQ(encodeCommand(SetMode{2}), "SMODE 2\n");
  EXPECT_EQ(encodeCommand(GetMode{}), "GMODE\n");
  EXPECT_EQ(encodeCommand(SetSendLevel{5}), "SSEND 5\n");
  EXPECT_EQ(encodeCommand(SetVelocity{{1024, -1024, 0}}), "SV 1024 -1024 0\n");
  EXPECT_EQ(encodeCommand(SetEncoder{1, 1000, 8200, 14}), "SENCO M1 1000 8200 14\n");
  EXPECT_EQ(encodeCommand(GetEncoder{3}), "GENCO M3\n");
  EXPECT_EQ(encodeCommand(SetVelocityGains{2, 25, 120, 0}), "SVREG M2 25 120 0\n");
  EXPECT_EQ(encodeCommand(GetVelocityGains{2}), "GVREG M2\n");
  EXPECT_EQ(encodeCommand(SetCurrentLimits{1, 717, 358}), "SCLIM M1 717 358\n");
  EXPECT_EQ(encodeCommand(SetThermalModel{1, 27, 2, 16}), "STMCO M1 27 2 16\n");
  EXPECT_EQ(encodeCommand(SetThermalSwitch{3, 155, 50}), "STSCO M3 155 50\n");
  EXPECT_EQ(encodeCommand(GetSupplyVoltage{}), "GADC UB\n");
  EXPECT_EQ(encodeCommand(GetWindingTemperatures{}), "GWTEM\n");
  EXPECT_EQ(encodeCommand(SetPort1{3}), "SP1L 3\n");
  EXPECT_EQ(encodeCommand(SetWatchdog{25}), "SMZNM 25\n");
  EXPECT_EQ(encodeCommand(ResetBoard{}), "SRESET TMC\n");
}

TEST(Tmc200Codec, RejectsOutOfRangeCommandsWhenEncoding) {
  EXPECT_THROW(encodeCommand(SetVelocity{{1025, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetSendLevel{6}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetEncoder{4, 1000, 8200, 14}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetVelocityGains{1, 1001, 0, 0}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetPort1{4}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetThermalModel{1, 0, 2, 16}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetThermalSwitch{1, 50, 50}), std::invalid_argument);
  EXPECT_THROW(encodeCommand(SetCurrentLimits{1, 300, 400}), std::invalid_argument);
}

TEST(Tmc200Codec, EveryCommandRoundTripsThroughTheBoardParser) {
  const std::vector<Command> commands = {
      SetMode{2}, GetMode{}, SetSendLevel{3}, SetVelocity{{-5, 0, 1023}}, SetEncoder{2, 1000, 8200, 14},
      GetEncoder{1}, SetVelocityGains{3, 25, 120, 7}, GetVelocityGains{3}, SetCurrentLimits{2, 717, 358},
      SetThermalModel{1, 30, 3, 20}, SetThermalSwitch{2, 120, 40}, GetSupplyVoltage{},
      GetWindingTemperatures{}, SetPort1{1}, SetWatchdog{25}, ResetBoard{}};
  ASSERT_EQ(commands.size(), std::variant_size_v<Command>);
  for (const Command& c : commands) {
    const std::string line = encodeCommand(c);
    ParseResult<Command> back = parseCommand(line);
    ASSERT_TRUE(std::holds_alternative<Command>(back)) << line << std::get<ParseError>(back).message;
    EXPECT_EQ(std::get<Command>(back).index(), c.index()) << line;
    EXPECT_EQ(encodeCommand(std::get<Command>(back)), line) << "not the same values";
  }
}

TEST(Tmc200Codec, BoardParserAcceptsTrailingSpacesAndCr) {
  for (const char* line : {"SV 1 2 3 \r\n", "SV 1 2 3\r", "SV 1 2 3  \t", "SV  1   2 3"}) {
    ParseResult<Command> r = parseCommand(line);
    ASSERT_TRUE(std::holds_alternative<Command>(r)) << line;
    EXPECT_EQ(encodeCommand(std::get<Command>(r)), "SV 1 2 3\n");
  }
}

TEST(Tmc200Codec, BoardParserRejectsMalformedCommands) {
  for (const char* line : {"", "XYZ", "SV 1 2", "SV 1 2 3 4", "SV 1 2 x", "SV 2000 0 0", "SENCO 1 1000 8200 14",
                           "SENCO M4 1000 8200 14", "GADC", "GADC XX", "SRESET", "SRESET NOW", "SSEND 9",
                           "SP1L -1", "sv 1 2 3", "SV 99999999999999999999 0 0"}) {
    EXPECT_TRUE(std::holds_alternative<ParseError>(parseCommand(line))) << "'" << line << "'";
  }
}

TEST(Tmc200Codec, ParsesEverySimpleAnswerForm) {
  expectAnswer<OkAnswer>("OK");
  expectAnswer<ErrAnswer>("ERR");
  EXPECT_EQ(expectAnswer<ModeAnswer>("MODE 2").mode, 2);
  const auto enco = expectAnswer<EncoderAnswer>("ENCO M2 1000 8200 14");
  EXPECT_EQ(enco.motor, 2);
  EXPECT_EQ(enco.pulses2, 1000);
  EXPECT_EQ(enco.max_rpm, 8200);
  EXPECT_EQ(enco.distance_per_step, 14);
  const auto vreg = expectAnswer<GainsAnswer>("VREG M3 25 120 0");
  EXPECT_EQ(vreg.motor, 3);
  EXPECT_EQ(vreg.kp, 25);
  EXPECT_EQ(vreg.ki, 120);
  EXPECT_EQ(vreg.kd, 0);
  EXPECT_EQ(expectAnswer<GainsAnswer>("VREG 1 1 2 3").motor, 1) << "bare motor number (lenient)";
  EXPECT_EQ(expectAnswer<SupplyAnswer>("ADC UB 517").ticks, 517);
  const auto wtem = expectAnswer<TemperatureAnswer>("WTEM 27 31 -2");
  EXPECT_EQ(wtem.celsius[0], 27);
  EXPECT_EQ(wtem.celsius[1], 31);
  EXPECT_EQ(wtem.celsius[2], -2);
}

TEST(Tmc200Codec, EveryLineEndingAndTrailingBlankIsAccepted) {
  for (const char* line : {"OK", "OK\n", "OK\r\n", "OK\n\r", "OK\r", "OK  ", "OK\t", "OK \t\r", " OK"}) {
    expectAnswer<OkAnswer>(line);
  }
  EXPECT_EQ(expectAnswer<ModeAnswer>("MODE 2 \r\n").mode, 2);
}

TEST(Tmc200Codec, FeedbackGroupsAreFoundByKeyInAnyOrder) {
  const auto a = expectAnswer<FeedbackAnswer>(
      "V 10 -20 30\tC 1 2 3\tx 7\tdT 20\tD 5 6 7\tO 100 -200 300\tBE 0\tUB 517\tTEM 30 31 32\tSS 4");
  const auto b = expectAnswer<FeedbackAnswer>(
      "SS 4\tTEM 30 31 32\tUB 517\tBE 0\tO 100 -200 300\tD 5 6 7\tdT 20\tx 7\tC 1 2 3\tV 10 -20 30");
  for (const FeedbackAnswer* f : {&a, &b}) {
    ASSERT_TRUE(f->velocity && f->current && f->counter && f->cycle_time && f->pwm && f->power_stage_errors &&
                f->supply_ticks && f->temperature && f->cutout_flags);
    EXPECT_EQ(*f->velocity, (std::array<int, 3>{10, -20, 30}));
    EXPECT_EQ(*f->current, (std::array<int, 3>{1, 2, 3}));
    EXPECT_EQ(*f->counter, 7);
    EXPECT_EQ(*f->cycle_time, 20);
    EXPECT_EQ(f->distance, (std::vector<int>{5, 6, 7}));
    EXPECT_EQ(*f->pwm, (std::array<int, 3>{100, -200, 300}));
    EXPECT_EQ(*f->power_stage_errors, 0);
    EXPECT_EQ(*f->supply_ticks, 517);
    EXPECT_EQ(*f->temperature, (std::array<int, 3>{30, 31, 32}));
    EXPECT_EQ(*f->cutout_flags, 4);
  }
}

TEST(Tmc200Codec, FeedbackToleratesSpacesForTabsAndUnknownGroups) {
  const auto f = expectAnswer<FeedbackAnswer>("V 1 2 3  C 4 5 6 \t NEW 9 9\tx 0\r\n");
  ASSERT_TRUE(f.velocity && f.current && f.counter);
  EXPECT_EQ((*f.current)[2], 6);
  EXPECT_EQ(f.unknown_groups, 1);
  const auto level1 = expectAnswer<FeedbackAnswer>("V -1024 0 1024");
  EXPECT_FALSE(level1.current.has_value());
  EXPECT_TRUE(level1.distance.empty());
}

TEST(Tmc200Codec, MalformedAnswersAreParseErrors) {
  for (const char* line :
       {"", "\r\n", "   ", "OK OK", "ERR 1", "MODE", "MODE x", "MODE 1 2", "ENCO M1 1 2", "ENCO M9 1 2 3",
        "ADC 517", "ADC UB", "ADC XY 1", "WTEM 1 2", "V 1 2", "V 1 2 3 4", "V 1 2 3\tV 1 2 3", "V 1 2 x",
        "V 1 2 3\tx 256", "V 1 2 3\tSS 8", "V 5000 0 0", "V 1 2 3\tUB 99999999999", "12 V 1 2 3", "FOO 1",
        "V 1 2 3\tC 1 2 3 4", "V 1\x01 2 3", "OK\x80", "V 1 2 3\tD", "V -- 1 2", "V +-1 2 3", "V 1-2 3 4"}) {
    EXPECT_TRUE(isParseError(line)) << "'" << line << "'";
  }
}

TEST(Tmc200Codec, AnswersRoundTripThroughEncodeAndParse) {
  FeedbackAnswer fb;
  fb.velocity = {1, -2, 3};
  fb.current = {4, 5, -6};
  fb.counter = 255;
  fb.cycle_time = 20;
  fb.distance = {-9, 8, 7};
  fb.pwm = {-1024, 0, 1024};
  fb.power_stage_errors = 3;
  fb.supply_ticks = 540;
  fb.temperature = {27, 28, 29};
  fb.cutout_flags = 7;
  const std::vector<Answer> answers = {OkAnswer{}, ErrAnswer{}, ModeAnswer{2}, EncoderAnswer{1, 1000, 8200, 14},
                                       GainsAnswer{3, 25, 120, 0}, SupplyAnswer{517},
                                       TemperatureAnswer{{27, 40, 155}}, fb};
  ASSERT_EQ(answers.size(), std::variant_size_v<Answer>);
  for (const Answer& a : answers) {
    const std::string line = encodeAnswer(a);
    for (const char* end : {"\n", "\r\n", "\n\r"}) {
      ParseResult<Answer> back = parseAnswer(line + end);
      ASSERT_TRUE(std::holds_alternative<Answer>(back)) << line;
      EXPECT_EQ(std::get<Answer>(back).index(), a.index());
      EXPECT_EQ(encodeAnswer(std::get<Answer>(back)), line);
    }
  }
  EXPECT_EQ(encodeAnswer(fb),
            "V 1 -2 3\tC 4 5 -6\tx 255\tdT 20\tD -9 8 7\tO -1024 0 1024\tBE 3\tUB 540\tTEM 27 28 29\tSS 7");
}

TEST(Tmc200Codec, ExpectedAnswerKindsMatchTheParsedKinds) {
  EXPECT_EQ(expectedAnswer(SetVelocity{}), AnswerKind::kFeedback);
  EXPECT_EQ(expectedAnswer(GetMode{}), AnswerKind::kMode);
  EXPECT_EQ(expectedAnswer(GetEncoder{}), AnswerKind::kEncoder);
  EXPECT_EQ(expectedAnswer(GetVelocityGains{}), AnswerKind::kGains);
  EXPECT_EQ(expectedAnswer(GetSupplyVoltage{}), AnswerKind::kSupply);
  EXPECT_EQ(expectedAnswer(GetWindingTemperatures{}), AnswerKind::kTemperature);
  EXPECT_EQ(expectedAnswer(ResetBoard{}), AnswerKind::kNone);
  for (const Command& c : std::vector<Command>{SetMode{}, SetSendLevel{}, SetEncoder{1, 1, 1, 1},
                                              SetVelocityGains{}, SetCurrentLimits{}, SetThermalModel{},
                                              SetThermalSwitch{}, SetPort1{}, SetWatchdog{}}) {
    EXPECT_EQ(expectedAnswer(c), AnswerKind::kOk) << keywordOf(c);
  }
  EXPECT_EQ(kindOf(std::get<Answer>(parseAnswer("MODE 1"))), AnswerKind::kMode);
  EXPECT_EQ(kindOf(std::get<Answer>(parseAnswer("V 1 2 3"))), AnswerKind::kFeedback);
  EXPECT_EQ(keywordOf(SetVelocity{}), "SV");
  EXPECT_EQ(keywordOf(ResetBoard{}), "SRESET");
}

}  // namespace
}  // namespace omni::hw::tmc200

// The config reader: every class of error gives its one exact line (source, key, expectation);
// defaults, file values and overrides merge in that order; the schema's own mistakes are
// logic errors.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "frame/config.hpp"
#include "frame_test_support.hpp"

namespace omni::frame {
namespace {

// A small schema in the shape a service declares.
ConfigSchema exampleSchema() {
  ConfigSchema s;
  s.integer("robot", "the robot's number in its team").range(1, 8);
  s.choice("tactics.controller", {"op", "vv"},
           "path following: orthogonal projection or virtual vehicle")
      .defaults("op");
  s.number("tactics.max_speed", "desired speed v_d [m/s]").range(0.1, 5).defaults(1.0);
  s.flag("tactics.dribble", "whether to dribble the ball").defaults(false);
  s.numbers("tactics.gains", "rotation PD gains k_p, k_d, k_i")
      .length(3)
      .atLeast(0)
      .defaults(std::vector<double>{1.0, 0.5, 0.0});
  s.text("robot_server.device", "serial port of the motor board").defaults("/dev/ttyUSB0");
  s.integer("robot_server.baud", "serial baud rate").atLeast(1200).optional();
  return s;
}

// The message of the ConfigError that `f` throws ("" if it throws none).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string parseError(const std::string& yaml, const std::vector<ConfigOverride>& overrides = {}) {
  return errorOf([&] { exampleSchema().parse(yaml, "robot.yaml", overrides); });
}

TEST(ConfigErrors, EnumNamesFileLineKeyAndAllowedValues) {
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  controller: xx\n"),
            "robot.yaml:3: tactics.controller: expected one of op|vv, got 'xx'");
}

TEST(ConfigErrors, NumberOutOfRangeShowsTheRangeAndTheNumber) {
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  max_speed: -3\n"),
            "robot.yaml:3: tactics.max_speed: expected a number in [0.1, 5], got -3");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  max_speed: 5.01\n"),
            "robot.yaml:3: tactics.max_speed: expected a number in [0.1, 5], got 5.01");
}

TEST(ConfigErrors, NumberOfTheWrongTypeIsQuoted) {
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  max_speed: fast\n"),
            "robot.yaml:3: tactics.max_speed: expected a number in [0.1, 5], got 'fast'");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  max_speed: .inf\n"),
            "robot.yaml:3: tactics.max_speed: expected a number in [0.1, 5], got '.inf'");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  max_speed:\n"),
            "robot.yaml:3: tactics.max_speed: expected a number in [0.1, 5], got nothing");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  max_speed: [1]\n"),
            "robot.yaml:3: tactics.max_speed: expected a number in [0.1, 5], got a list");
}

TEST(ConfigErrors, IntegersAreWholeAndInRange) {
  EXPECT_EQ(parseError("robot: 9\n"), "robot.yaml:1: robot: expected an integer in [1, 8], got 9");
  EXPECT_EQ(parseError("robot: 2.5\n"),
            "robot.yaml:1: robot: expected an integer in [1, 8], got 2.5");
  EXPECT_EQ(parseError("robot: two\n"),
            "robot.yaml:1: robot: expected an integer in [1, 8], got 'two'");
  EXPECT_EQ(parseError("robot: 2\nrobot_server:\n  baud: 300\n"),
            "robot.yaml:3: robot_server.baud: expected an integer >= 1200, got 300");
}

TEST(ConfigErrors, BoolsAreTrueOrFalseOnly) {
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  dribble: yes\n"),
            "robot.yaml:3: tactics.dribble: expected true or false, got 'yes'");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  dribble: 1\n"),
            "robot.yaml:3: tactics.dribble: expected true or false, got 1");
}

TEST(ConfigErrors, ListsNameTheBadElementOrTheLength) {
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  gains: [1, -1, 0]\n"),
            "robot.yaml:3: tactics.gains[1]: expected a number >= 0, got -1");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  gains: [1, 2]\n"),
            "robot.yaml:3: tactics.gains: expected a list of 3 numbers >= 0, got a list of 2");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  gains: 5\n"),
            "robot.yaml:3: tactics.gains: expected a list of 3 numbers >= 0, got 5");
  // A block list reports the element's own line.
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  gains:\n    - 1\n    - x\n    - 2\n"),
            "robot.yaml:5: tactics.gains[1]: expected a number >= 0, got 'x'");
}

TEST(ConfigErrors, UnknownKeySuggestsTheClosestName) {
  EXPECT_EQ(
      parseError("robot: 2\ntactics:\n  contoller: vv\n"),
      "robot.yaml:3: tactics.contoller: unknown key 'contoller' (did you mean 'controller'?)");
  EXPECT_EQ(parseError("robot: 2\ntactcis:\n  controller: vv\n"),
            "robot.yaml:2: tactcis: unknown key 'tactcis' (did you mean 'tactics'?)");
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  Max_Speed: 2\n"),
            "robot.yaml:3: tactics.Max_Speed: unknown key 'Max_Speed' (did you mean 'max_speed'?)");
}

TEST(ConfigErrors, UnknownKeyWithoutCloseNameListsTheKeysAllowedThere) {
  EXPECT_EQ(parseError("robot: 2\ntactics:\n  kicker: 3\n"),
            "robot.yaml:3: tactics.kicker: unknown key 'kicker' (allowed here: controller, "
            "max_speed, dribble, gains)");
}

TEST(ConfigErrors, MissingRequiredKeyNamesItsMeaningAndExpectation) {
  EXPECT_EQ(parseError("tactics:\n  controller: vv\n"),
            "robot.yaml: robot: missing required key: the robot's number in its team (expected an "
            "integer in [1, 8])");
  EXPECT_EQ(errorOf([] { exampleSchema().defaults(); }),
            "(no config file): robot: missing required key: the robot's number in its team "
            "(expected an integer in [1, 8])");
}

TEST(ConfigErrors, StructureErrors) {
  EXPECT_EQ(parseError("robot: 2\ntactics: 3\n"),
            "robot.yaml:2: tactics: expected a section of keys, got 3");
  EXPECT_EQ(parseError("robot: 2\nrobot: 3\n"),
            "robot.yaml:2: robot: duplicate key (first given on line 1)");
  EXPECT_EQ(parseError("- robot\n- tactics\n"),
            "robot.yaml:1: expected a map of keys at the top level, got a list");
  EXPECT_EQ(parseError("robot: 2\n---\nrobot: 3\n"),
            "robot.yaml:3: expected one YAML document, found 2");
}

TEST(ConfigErrors, MalformedYamlFileGivesFileAndLine) {
  const test::TempDir dir;
  const auto file =
      dir.write("bad.yaml", "robot: 2\ntactics:\n  controller: op\n   max_speed: 1\n");
  EXPECT_EQ(errorOf([&] { exampleSchema().load(file); }),
            file.string() + ":4: malformed YAML: illegal map value (column 13)");

  const auto unclosed = dir.write("unclosed.yaml", "robot: 2\ntactics:\n  gains: [1, 2\n");
  const std::string message = errorOf([&] { exampleSchema().load(unclosed); });
  EXPECT_EQ(message.rfind(unclosed.string() + ":", 0), 0u) << message;
  EXPECT_NE(message.find(": malformed YAML: "), std::string::npos) << message;
}

TEST(ConfigErrors, UnreadableFileNamesTheFileAndTheReason) {
  const test::TempDir dir;
  const auto missing = dir.path() / "missing.yaml";
  EXPECT_EQ(errorOf([&] { exampleSchema().load(missing); }),
            missing.string() + ": cannot open config file: No such file or directory");
  EXPECT_EQ(errorOf([&] { exampleSchema().load(dir.path()); }),
            dir.path().string() + ": cannot read config file: it is a directory");
}

TEST(ConfigErrors, EveryMessageIsOneLine) {
  const std::string message = parseError("robot: 2\ntactics:\n  controller: \"a\\nb\"\n");
  EXPECT_EQ(message, "robot.yaml:3: tactics.controller: expected one of op|vv, got 'a\\nb'");
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(ConfigErrors, FieldsAreAvailableSeparately) {
  try {
    exampleSchema().parse("robot: 2\ntactics:\n  controller: xx\n", "robot.yaml");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.source(), "robot.yaml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "tactics.controller");
    EXPECT_EQ(e.problem(), "expected one of op|vv, got 'xx'");
  }
}

TEST(ConfigValues, DefaultsApplyWhereTheFileIsSilent) {
  const Config c = exampleSchema().parse("robot: 2\n", "robot.yaml");
  EXPECT_EQ(c.get<int>("robot"), 2);
  EXPECT_EQ(c.origin("robot"), "robot.yaml:1");
  EXPECT_EQ(c.get<std::string>("tactics.controller"), "op");
  EXPECT_EQ(c.origin("tactics.controller"), "default");
  EXPECT_DOUBLE_EQ(c.get<double>("tactics.max_speed"), 1.0);
  EXPECT_FALSE(c.get<bool>("tactics.dribble"));
  EXPECT_EQ(c.get<std::vector<double>>("tactics.gains"), (std::vector<double>{1.0, 0.5, 0.0}));
  EXPECT_EQ(c.get<std::string>("robot_server.device"), "/dev/ttyUSB0");
  EXPECT_FALSE(c.has("robot_server.baud"));
  EXPECT_EQ(c.find<int>("robot_server.baud"), std::nullopt);
  EXPECT_EQ(c.origin("robot_server.baud"), "");
}

TEST(ConfigValues, TypedValuesFromTheFile) {
  const Config c = exampleSchema().parse(
      "robot: +3\n"
      "tactics:\n"
      "  controller: vv\n"
      "  max_speed: 2\n"  // an integer is a fine number
      "  dribble: True\n"
      "  gains:\n"
      "    - 2\n"
      "    - 0.25\n"
      "    - 1e-3\n"
      "robot_server:\n"
      "  device: \"/dev/ttyS1\"\n"
      "  baud: 57600\n",
      "robot.yaml");
  EXPECT_EQ(c.get<int>("robot"), 3);
  EXPECT_EQ(c.get<std::string>("tactics.controller"), "vv");
  EXPECT_DOUBLE_EQ(c.get<double>("tactics.max_speed"), 2.0);
  EXPECT_TRUE(c.get<bool>("tactics.dribble"));
  EXPECT_EQ(c.get<std::vector<double>>("tactics.gains"), (std::vector<double>{2.0, 0.25, 1e-3}));
  EXPECT_EQ(c.get<std::string>("robot_server.device"), "/dev/ttyS1");
  EXPECT_EQ(c.get<std::int64_t>("robot_server.baud"), 57600);
  EXPECT_EQ(c.origin("robot_server.baud"), "robot.yaml:12");
}

TEST(ConfigValues, RangeBoundsAreInclusive) {
  const auto s = exampleSchema();
  EXPECT_DOUBLE_EQ(
      s.parse("robot: 1\ntactics: {max_speed: 0.1}\n", "f").get<double>("tactics.max_speed"), 0.1);
  EXPECT_DOUBLE_EQ(
      s.parse("robot: 8\ntactics: {max_speed: 5}\n", "f").get<double>("tactics.max_speed"), 5.0);
  EXPECT_EQ(s.parse("robot: 8\n", "f").get<int>("robot"), 8);
}

TEST(ConfigValues, EmptyFileAndEmptySectionKeepTheDefaults) {
  const auto s = exampleSchema();
  const Config empty = s.parse("# nothing but a comment\n", "f", {{"robot", "4"}});
  EXPECT_EQ(empty.get<std::string>("tactics.controller"), "op");
  const Config empty_section = s.parse("robot: 4\ntactics:\n", "f");
  EXPECT_DOUBLE_EQ(empty_section.get<double>("tactics.max_speed"), 1.0);
}

TEST(ConfigValues, DeeplyNestedKeys) {
  ConfigSchema s;
  s.number("environment_model.ball.hinf.gamma", "H-infinity attenuation level")
      .atLeast(0)
      .defaults(2.0);
  const Config c = s.parse("environment_model:\n  ball:\n    hinf:\n      gamma: 3.5\n", "f");
  EXPECT_DOUBLE_EQ(c.get<double>("environment_model.ball.hinf.gamma"), 3.5);
  EXPECT_DOUBLE_EQ(c.section("environment_model").section("ball").get<double>("hinf.gamma"), 3.5);
  EXPECT_EQ(
      errorOf([&] { s.parse("environment_model:\n  ball:\n    hinf:\n      gama: 1\n", "f"); }),
      "f:4: environment_model.ball.hinf.gama: unknown key 'gama' (did you mean 'gamma'?)");
}

TEST(ConfigValues, SectionViewReadsRelativeKeys) {
  const Config c = exampleSchema().parse("robot: 2\ntactics:\n  controller: vv\n", "f");
  const ConfigSection tactics = c.section("tactics");
  EXPECT_EQ(tactics.get<std::string>("controller"), "vv");
  EXPECT_TRUE(tactics.has("max_speed"));
  EXPECT_EQ(tactics.path("gains"), "tactics.gains");
  EXPECT_EQ(c.section("robot_server").find<int>("baud"), std::nullopt);
}

TEST(ConfigOverrides, MergeOrderIsDefaultsThenFileThenSet) {
  const auto s = exampleSchema();
  const std::string file = "robot: 2\ntactics:\n  controller: vv\n  max_speed: 2\n";
  const Config no_set = s.parse(file, "robot.yaml");
  EXPECT_EQ(no_set.get<std::string>("tactics.controller"), "vv");  // file beats default

  const Config c =
      s.parse(file, "robot.yaml",
              {parseOverride("tactics.controller=op"), parseOverride("tactics.max_speed=3"),
               parseOverride("tactics.max_speed=4.5"),  // the last one wins
               parseOverride("tactics.dribble=true")});
  EXPECT_EQ(c.get<std::string>("tactics.controller"), "op");
  EXPECT_EQ(c.origin("tactics.controller"), "--set");
  EXPECT_DOUBLE_EQ(c.get<double>("tactics.max_speed"), 4.5);
  EXPECT_TRUE(c.get<bool>("tactics.dribble"));
  EXPECT_EQ(c.get<int>("robot"), 2);
  EXPECT_EQ(c.origin("robot"), "robot.yaml:1");
}

TEST(ConfigOverrides, ListsAndStringsFromTheCommandLine) {
  const Config c =
      exampleSchema().defaults({parseOverride("robot=5"), parseOverride("tactics.gains=[3, 2, 1]"),
                                parseOverride("robot_server.device=/dev/tty=A")});
  EXPECT_EQ(c.get<std::vector<double>>("tactics.gains"), (std::vector<double>{3, 2, 1}));
  EXPECT_EQ(c.get<std::string>("robot_server.device"), "/dev/tty=A");  // split at the first '='
  EXPECT_EQ(c.source(), "(no config file)");
}

TEST(ConfigOverrides, OverrideErrorsNameTheOption) {
  const auto over = [](const std::string& text) {
    return errorOf([&] { exampleSchema().defaults({{"robot", "2"}, parseOverride(text)}); });
  };
  EXPECT_EQ(over("tactics.max_speed=fast"),
            "--set: tactics.max_speed: expected a number in [0.1, 5], got 'fast'");
  EXPECT_EQ(over("tactics.controller=xx"),
            "--set: tactics.controller: expected one of op|vv, got 'xx'");
  EXPECT_EQ(over("tactics.contoller=vv"),
            "--set: tactics.contoller: unknown key 'contoller' (did you mean 'controller'?)");
  EXPECT_EQ(over("tactic.controller=vv"),
            "--set: tactic: unknown key 'tactic' (did you mean 'tactics'?)");
  EXPECT_EQ(over("tactics=vv"),
            "--set: tactics: is a section, not a value (set one of its keys, e.g. "
            "'tactics.controller')");
  EXPECT_EQ(over("robot.id=3"),
            "--set: robot.id: unknown key 'id' ('robot' is a value, not a section)");
  EXPECT_EQ(over("tactics.gains=[1, 2"),
            "--set: tactics.gains: expected a list of 3 numbers >= 0, got '[1, 2'");
  EXPECT_EQ(errorOf([] { parseOverride("tactics.controller"); }),
            "--set: 'tactics.controller' is not of the form key=value");
  EXPECT_EQ(errorOf([] { parseOverride("=vv"); }), "--set: '=vv' has no key before '='");
}

TEST(ConfigSkippedSections, AnotherProgramsSectionIsAcceptedUnread) {
  ConfigSchema s = exampleSchema();
  s.skipSection("environment_model");
  const Config c =
      s.parse("robot: 2\nenvironment_model:\n  anything: [1, {x: y}]\n  nested: {deep: 3}\n", "f",
              {parseOverride("environment_model.filter=kalman")});
  EXPECT_EQ(c.get<int>("robot"), 2);
  EXPECT_TRUE(s.declares("environment_model"));
  EXPECT_FALSE(s.declares("image_server"));
  // A misspelt section is still caught, with the skipped one among the suggestions.
  EXPECT_EQ(errorOf([&] { s.parse("robot: 2\nenvironment_modle: {}\n", "f"); }),
            "f:2: environment_modle: unknown key 'environment_modle' (did you mean "
            "'environment_model'?)");
}

TEST(ConfigDump, PrintedConfigurationLoadsBackToTheSameValues) {
  const auto s = exampleSchema();
  const Config c = s.parse(
      "robot: 2\ntactics:\n  gains: [0.5, 0, 2]\n", "robot.yaml",
      {parseOverride("tactics.controller=vv"), parseOverride("robot_server.device=my port \"A\"")});
  const std::string yaml = c.toYaml();
  EXPECT_NE(yaml.find("  controller: vv  # --set - path following: orthogonal projection or "
                      "virtual vehicle\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("robot: 2  # robot.yaml:1 - the robot's number in its team\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("  # baud: (not set) - serial baud rate\n"), std::string::npos) << yaml;

  const Config again = s.parse(yaml, "dump.yaml");
  for (const auto& key : c.keys()) {
    EXPECT_EQ(c.has(key), again.has(key)) << key;
  }
  EXPECT_EQ(again.get<std::string>("tactics.controller"), "vv");
  EXPECT_EQ(again.get<std::vector<double>>("tactics.gains"), (std::vector<double>{0.5, 0, 2}));
  EXPECT_EQ(again.get<std::string>("robot_server.device"), "my port \"A\"");
  EXPECT_DOUBLE_EQ(again.get<double>("tactics.max_speed"), 1.0);
}

TEST(ConfigProgrammingErrors, ReadingWithTheWrongTypeOrAnUndeclaredKey) {
  const Config c = exampleSchema().parse("robot: 2\n", "f");
  EXPECT_THROW(c.get<double>("tactics.controller"), std::logic_error);
  EXPECT_THROW(c.get<double>("robot"), std::logic_error);  // an Int key reads as int/int64
  EXPECT_THROW(c.get<int>("tactics.nothing"), std::logic_error);
  EXPECT_THROW(c.get<std::int64_t>("robot_server.baud"), std::logic_error);  // optional, unset
  EXPECT_THROW(c.find<bool>("robot_server.baud"), std::logic_error);
}

TEST(ConfigProgrammingErrors, IntThatDoesNotFitAnInt) {
  ConfigSchema s;
  s.integer("big", "a large count").defaults(std::int64_t{1} << 40);
  const Config c = s.defaults();
  EXPECT_EQ(c.get<std::int64_t>("big"), std::int64_t{1} << 40);
  EXPECT_THROW(c.get<int>("big"), std::out_of_range);
}

TEST(ConfigProgrammingErrors, SchemaMistakesAreLogicErrors) {
  ConfigSchema s;
  s.number("a.b", "a number").defaults(1.0);
  EXPECT_THROW(s.number("a.b", "again"), std::logic_error);            // declared twice
  EXPECT_THROW(s.number("a", "a section already"), std::logic_error);  // a is a section
  EXPECT_THROW(s.number("a.b.c", "inside a key"), std::logic_error);
  EXPECT_THROW(s.number("Upper", "capital"), std::logic_error);
  EXPECT_THROW(s.number("x..y", "empty component"), std::logic_error);
  EXPECT_THROW(s.number("x", ""), std::logic_error);
  EXPECT_THROW(s.number("y", "two\nlines"), std::logic_error);
  EXPECT_THROW(s.text("t", "a string").range(0, 1), std::logic_error);
  EXPECT_THROW(s.integer("i", "an int").range(0.5, 2), std::logic_error);
  EXPECT_THROW(s.integer("j", "an int").range(3, 2), std::logic_error);
  EXPECT_THROW(s.flag("f", "a flag").defaults(1.0), std::logic_error);
  EXPECT_THROW(s.integer("k", "an int").defaults(1.5), std::logic_error);
  EXPECT_THROW(s.choice("c", {}, "no values"), std::logic_error);
  EXPECT_THROW(s.choice("d", {"x", "x"}, "repeated"), std::logic_error);
  EXPECT_THROW(s.number("e", "with default").defaults(1.0).required(), std::logic_error);
  EXPECT_THROW(s.skipSection("a"), std::logic_error);

  ConfigSchema bad_default;
  bad_default.number("speed", "a speed").range(0, 1).defaults(2.0);
  EXPECT_THROW(bad_default.defaults(), std::logic_error);
}

TEST(ConfigSpec, ExpectationTexts) {
  ConfigSchema s;
  EXPECT_EQ(s.numbers("a", "x").expectation(), "a list of numbers");
  EXPECT_EQ(s.numbers("b", "x").length(2, 4).range(-1, 1).expectation(),
            "a list of 2 to 4 numbers in [-1, 1]");
  EXPECT_EQ(s.numbers("c", "x").length(1).expectation(), "a list of 1 number");
  EXPECT_EQ(s.number("d", "x").atMost(1e-7).expectation(), "a number <= 1e-07");
  EXPECT_EQ(s.text("e", "x").expectation(), "a string");
  EXPECT_EQ(s.integer("f", "x").expectation(), "an integer");
}

}  // namespace
}  // namespace omni::frame

// parseJsonCommand: the whole command table, pretty or compact JSON, any key order, robotID,
// empty commands, unknown commands, malformed JSON and binary junk.

#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "referee_bridge/command_parser.hpp"

namespace omni::referee_bridge {
namespace {

using namespace std::string_literals;

RefboxMessage message(const std::string& frame) {
  ParseResult r = parseJsonCommand(frame);
  EXPECT_TRUE(std::holds_alternative<RefboxMessage>(r)) << frame;
  if (auto* m = std::get_if<RefboxMessage>(&r)) return *m;
  return {};
}

ParseError failure(const std::string& frame) {
  ParseResult r = parseJsonCommand(frame);
  EXPECT_TRUE(std::holds_alternative<ParseFailure>(r)) << frame;
  if (auto* f = std::get_if<ParseFailure>(&r)) return f->error;
  return ParseError::Malformed;
}

struct Row {
  const char* name;
  Command command;
  bool team;
};

// REFBOX.md's table.
const Row kTable[] = {
    {"START", Command::Start, false},
    {"STOP", Command::Stop, false},
    {"DROP_BALL", Command::DropBall, false},
    {"PARK", Command::Park, false},
    {"FIRST_HALF", Command::FirstHalf, false},
    {"SECOND_HALF", Command::SecondHalf, false},
    {"FIRST_HALF_OVERTIME", Command::FirstHalfOvertime, false},
    {"SECOND_HALF_OVERTIME", Command::SecondHalfOvertime, false},
    {"HALF_TIME", Command::HalfTime, false},
    {"END_GAME", Command::EndGame, false},
    {"GAMEOVER", Command::GameOver, false},
    {"GAME_OVER", Command::GameOver, false},
    {"RESET", Command::Reset, false},
    {"WELCOME", Command::Welcome, true},
    {"KICKOFF", Command::Kickoff, true},
    {"FREEKICK", Command::Freekick, true},
    {"GOALKICK", Command::Goalkick, true},
    {"THROWIN", Command::Throwin, true},
    {"CORNER", Command::Corner, true},
    {"PENALTY", Command::Penalty, true},
    {"GOAL", Command::Goal, true},
    {"SUBGOAL", Command::Subgoal, true},
    {"REPAIR", Command::Repair, true},
    {"REPAIR_END", Command::RepairEnd, true},
    {"YELLOW_CARD", Command::YellowCard, true},
    {"DOUBLE_YELLOW", Command::DoubleYellow, true},
    {"RED_CARD", Command::RedCard, true},
    {"SUBSTITUTION", Command::Substitution, true},
    {"IS_ALIVE", Command::IsAlive, true},
};

TEST(CommandParser, EveryCommandOfTheTablePrettyPrintedAsTheRefBoxSendsIt) {
  for (const Row& row : kTable) {
    const std::string target = row.team ? "224.16.32.127:1" : "";
    const std::string frame = "{\n  \"robotID\": 5,\n  \"command\": \"" + std::string(row.name) +
                              "\",\n  \"targetTeam\": \"" + target + "\"\n}";
    const RefboxMessage m = message(frame);
    EXPECT_EQ(m.command, row.command) << row.name;
    EXPECT_EQ(m.target_team, target) << row.name;
    EXPECT_EQ(m.robot_id, namesRobot(row.command) ? 5 : 0) << row.name;
    EXPECT_EQ(isTeamCommand(m.command), row.team) << row.name;
  }
}

TEST(CommandParser, TheTableIsComplete) {
  for (int i = 0; i < kCommandCount; ++i) {
    const auto c = static_cast<Command>(i);
    EXPECT_EQ(commandFromName(commandName(c)), c) << commandName(c);
  }
}

TEST(CommandParser, CompactAndEveryKeyOrderReadTheSame) {
  const std::string variants[] = {
      R"({"command":"FREEKICK","targetTeam":"224.16.32.127","robotID":0})",
      R"({"targetTeam":"224.16.32.127","command":"FREEKICK","robotID":0})",
      R"({"robotID":0,"targetTeam":"224.16.32.127","command":"FREEKICK"})",
      R"({"targetTeam":"224.16.32.127","robotID":0,"command":"FREEKICK"})",
      "\t{ \"command\" : \"FREEKICK\" ,\r\n\"targetTeam\":\"224.16.32.127\" }\n",
      R"({"command":"FREEKICK","targetTeam":"224.16.32.127","extra":{"a":[1,2]}})",
  };
  for (const std::string& v : variants) {
    const RefboxMessage m = message(v);
    EXPECT_EQ(m.command, Command::Freekick) << v;
    EXPECT_EQ(m.target_team, "224.16.32.127") << v;
    EXPECT_EQ(m.robot_id, 0) << v;
  }
}

TEST(CommandParser, GlobalCommandsDropTheirTarget) {
  EXPECT_EQ(message(R"({"command":"STOP","targetTeam":"224.16.32.127"})").target_team, "");
  EXPECT_EQ(message(R"({"command":"START"})").target_team, "");
  EXPECT_EQ(message(R"({"command":"START","targetTeam":null})").command, Command::Start);
}

TEST(CommandParser, RobotIdOneToNinetyNineAsNumberOrDigits) {
  EXPECT_EQ(message(R"({"command":"SUBSTITUTION","targetTeam":"t","robotID":1})").robot_id, 1);
  EXPECT_EQ(message(R"({"command":"IS_ALIVE","targetTeam":"t","robotID":99})").robot_id, 99);
  EXPECT_EQ(message(R"({"command":"IS_ALIVE","targetTeam":"t","robotID":"42"})").robot_id, 42);
  EXPECT_EQ(message(R"({"command":"REPAIR","targetTeam":"t","robotID":3.0})").robot_id, 3);
  EXPECT_EQ(message(R"({"command":"REPAIR","targetTeam":"t"})").robot_id, 0);
  EXPECT_EQ(message(R"({"command":"REPAIR","targetTeam":"t","robotID":null})").robot_id, 0);
}

TEST(CommandParser, CommandsNotAboutARobotIgnoreRobotId) {
  for (const char* id : {"-1", "500", "\"x\"", "[1]", "{}", "2.5"}) {
    const std::string stop = std::string(R"({"command":"STOP","robotID":)") + id + "}";
    EXPECT_EQ(message(stop).command, Command::Stop) << stop;
    EXPECT_EQ(message(stop).robot_id, 0) << stop;
    const std::string kickoff =
        std::string(R"({"command":"KICKOFF","targetTeam":"t","robotID":)") + id + "}";
    EXPECT_EQ(message(kickoff).command, Command::Kickoff) << kickoff;
  }
}

TEST(CommandParser, SubstitutionAndIsAliveNeedARobot) {
  EXPECT_EQ(failure(R"({"command":"SUBSTITUTION","targetTeam":"t"})"), ParseError::Malformed);
  EXPECT_EQ(failure(R"({"command":"IS_ALIVE","targetTeam":"t","robotID":0})"),
            ParseError::Malformed);
}

TEST(CommandParser, RobotIdOutOfRangeOrOfAnotherTypeIsMalformed) {
  for (const char* command : {"IS_ALIVE", "YELLOW_CARD", "REPAIR"}) {
    for (const char* id : {"100", "-1", "2.5", "\"x\"", "\"\"", "[1]", "true", "1e9"}) {
      const std::string frame =
          std::string(R"({"command":")") + command + R"(","targetTeam":"t","robotID":)" + id + "}";
      EXPECT_EQ(failure(frame), ParseError::Malformed) << frame;
    }
  }
}

TEST(CommandParser, EmptyCommandIsIgnored) {
  EXPECT_TRUE(std::holds_alternative<Ignored>(
      parseJsonCommand(R"({"command":"","targetTeam":"224.16.32.127"})")));
  EXPECT_TRUE(std::holds_alternative<Ignored>(parseJsonCommand("{\n  \"command\": \"\"\n}")));
}

TEST(CommandParser, UnknownCommandsAreUnknown) {
  EXPECT_EQ(failure(R"({"command":"DANCE","targetTeam":""})"), ParseError::Unknown);
  EXPECT_EQ(failure(R"({"command":"start"})"), ParseError::Unknown);  // names are upper case
  EXPECT_EQ(failure(R"({"command":"GAME OVER"})"), ParseError::Unknown);
}

TEST(CommandParser, MalformedMessages) {
  const std::string frames[] = {
      R"({"command":"STOP")",   // unterminated
      R"({"command":STOP})",    // not JSON
      R"(["command","STOP"])",  // not an object
      R"("STOP")",
      R"({"targetTeam":"224.16.32.127"})",  // no command
      R"({"command":7})",                   // command not a string
      R"({"command":"KICKOFF"})",           // team command without a team
      R"({"command":"KICKOFF","targetTeam":""})",
      R"({"command":"GOAL","targetTeam":5})",  // target not a string
      R"({"command":"STOP"} trailing)",
      "",
      "   ",
      std::string(40, '[') + std::string(40, ']'),  // nested too deeply
  };
  for (const std::string& f : frames) EXPECT_EQ(failure(f), ParseError::Malformed) << f;
}

TEST(CommandParser, BinaryJunkIsJunk) {
  EXPECT_EQ(failure("\x01\x02\x03"s), ParseError::Junk);
  EXPECT_EQ(failure("{\"command\":\"STOP\"}\x7f"s), ParseError::Junk);
  EXPECT_EQ(failure("{\"command\":\"ST\xffOP\"}"s), ParseError::Junk);  // invalid UTF-8
  EXPECT_EQ(failure("{\"command\":\"\xc3\"}"s), ParseError::Junk);      // truncated sequence
  EXPECT_EQ(failure("\xed\xa0\x80"s), ParseError::Junk);                // a surrogate
  EXPECT_TRUE(isJsonText("{\"teamName\":\"Tübingen €\"}"));
}

TEST(CommandParser, PrintableEscapesAndCuts) {
  EXPECT_EQ(printable("a\x01"
                      "b"),
            "a\\x01b");
  EXPECT_EQ(printable(std::string(100, 'x'), 5), "xxxxx...");
}

}  // namespace
}  // namespace omni::referee_bridge

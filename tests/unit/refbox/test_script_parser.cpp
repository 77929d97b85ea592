// The command language: timed script lines sorted by time (stable), sides and literal ids,
// robots, EMPTY and RAW, comments; every kind of mistake refused with the line number; the
// interactive words; the help text names every command.

#include <gtest/gtest.h>

#include <string>

#include "refbox_commands.hpp"
#include "script_parser.hpp"

namespace omni::refbox {
namespace {

CommandRequest commandOf(const std::string& line) {
  const ParsedLine parsed = parseCommandLine(line);
  EXPECT_EQ(parsed.kind, ParsedLine::Kind::Command) << line;
  return parsed.request;
}

TEST(ScriptParser, TeamCommandWithSide) {
  EXPECT_EQ(commandOf("KICKOFF A"), (CommandRequest{"KICKOFF", TargetRef::onSide(0), {}}));
  EXPECT_EQ(commandOf("  freekick b  "), (CommandRequest{"FREEKICK", TargetRef::onSide(1), {}}));
}

TEST(ScriptParser, LiteralTeamId) {
  EXPECT_EQ(commandOf("GOAL 224.16.32.127:1"),
            (CommandRequest{"GOAL", TargetRef::literal("224.16.32.127:1"), {}}));
}

TEST(ScriptParser, CommandForBothTeams) {
  EXPECT_EQ(commandOf("STOP"), (CommandRequest{"STOP", TargetRef::none(), {}}));
  EXPECT_EQ(commandOf("GAMEOVER # the end"), (CommandRequest{"GAMEOVER", TargetRef::none(), {}}));
}

TEST(ScriptParser, Robots) {
  EXPECT_EQ(commandOf("SUBSTITUTION B 3 4 5"),
            (CommandRequest{"SUBSTITUTION", TargetRef::onSide(1), {3, 4, 5}}));
  EXPECT_EQ(commandOf("YELLOW_CARD A 99"),
            (CommandRequest{"YELLOW_CARD", TargetRef::onSide(0), {99}}));
  EXPECT_EQ(commandOf("REPAIR A"), (CommandRequest{"REPAIR", TargetRef::onSide(0), {}}));
}

TEST(ScriptParser, EmptyCommandAndRaw) {
  EXPECT_EQ(commandOf("EMPTY A"), (CommandRequest{"", TargetRef::onSide(0), {}}));
  const ParsedLine raw = parseCommandLine("RAW {\"command\": \"FOO\"} # kept");
  EXPECT_EQ(raw.kind, ParsedLine::Kind::Raw);
  EXPECT_EQ(raw.raw, "{\"command\": \"FOO\"} # kept");
}

TEST(ScriptParser, InteractiveWords) {
  EXPECT_EQ(parseCommandLine("help").kind, ParsedLine::Kind::Help);
  EXPECT_EQ(parseCommandLine("status").kind, ParsedLine::Kind::Status);
  EXPECT_EQ(parseCommandLine("quit").kind, ParsedLine::Kind::Quit);
  EXPECT_EQ(parseCommandLine("   ").kind, ParsedLine::Kind::Empty);
  EXPECT_EQ(parseCommandLine("# only a comment").kind, ParsedLine::Kind::Empty);
}

TEST(ScriptParser, MistakesAreRefused) {
  for (const char* line : {"FOO", "KICKOFF", "KICKOFF 3", "STOP A", "START 1", "SUBSTITUTION A",
                           "IS_ALIVE B", "SUBSTITUTION A 0", "SUBSTITUTION A 100",
                           "SUBSTITUTION A x", "GOAL A 3", "WELCOME A", "RAW", "KICKOFF A B"}) {
    EXPECT_THROW(parseCommandLine(line), ParseError) << line;
  }
}

TEST(ScriptParser, ScriptSortedByTimeStably) {
  const auto entries = parseScript(
      "# a match start\n"
      "\n"
      "2.5 START\n"
      "1 KICKOFF A\n"
      "2.5 RAW hello\n"
      "  1   FIRST_HALF  \n"
      "0.0 STOP\r\n");
  ASSERT_EQ(entries.size(), 5U);
  EXPECT_EQ(entries[0].action.request.command, "STOP");
  EXPECT_EQ(entries[0].line, 7);
  EXPECT_EQ(entries[1].action.request.command, "KICKOFF");
  EXPECT_EQ(entries[2].action.request.command, "FIRST_HALF");
  EXPECT_DOUBLE_EQ(entries[3].time_s, 2.5);
  EXPECT_EQ(entries[3].action.request.command, "START");
  EXPECT_EQ(entries[4].action.kind, ParsedLine::Kind::Raw);
}

TEST(ScriptParser, ScriptErrorsNameTheLine) {
  const auto message = [](const std::string& text) {
    try {
      parseScript(text);
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("1 STOP\nfoo START\n").rfind("line 2: ", 0), 0U);
  EXPECT_EQ(message("1 STOP\n\n-1 START\n").rfind("line 3: ", 0), 0U);
  EXPECT_EQ(message("nan START").rfind("line 1: ", 0), 0U);
  EXPECT_EQ(message("inf START").rfind("line 1: ", 0), 0U);
  EXPECT_EQ(message("1.5\n").rfind("line 1: ", 0), 0U);
  EXPECT_EQ(message("1 KICKOFF\n").rfind("line 1: ", 0), 0U);
  EXPECT_EQ(message("1 help\n").rfind("line 1: ", 0), 0U);
  EXPECT_TRUE(parseScript("").empty());
}

TEST(ScriptParser, HelpNamesEveryCommandButWelcome) {
  const std::string help = commandHelp();
  for (const CommandInfo& info : commandTable()) {
    if (info.name.empty() || info.name == kWelcome) {
      continue;
    }
    EXPECT_NE(help.find(" " + std::string(info.name)), std::string::npos) << info.name;
  }
  EXPECT_NE(help.find("EMPTY"), std::string::npos);
}

}  // namespace
}  // namespace omni::refbox

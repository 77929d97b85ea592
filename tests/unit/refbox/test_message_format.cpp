// The outgoing messages byte for byte: the real box's pretty print (2-space indent, "key": value),
// key order robotID, command, targetTeam, one NUL at the end; robotID only when given; strings
// escaped.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "message_format.hpp"

namespace omni::refbox {
namespace {

using namespace std::string_literals;

TEST(MessageFormat, CommandWithoutTeam) {
  EXPECT_EQ(formatMessage({"STOP", "", 0}),
            "{\n  \"command\": \"STOP\",\n  \"targetTeam\": \"\"\n}\0"s);
}

TEST(MessageFormat, CommandForATeam) {
  EXPECT_EQ(formatMessage({"KICKOFF", "224.16.32.127:1", 0}),
            "{\n  \"command\": \"KICKOFF\",\n  \"targetTeam\": \"224.16.32.127:1\"\n}\0"s);
}

TEST(MessageFormat, RobotIdComesFirst) {
  EXPECT_EQ(formatMessage({"SUBSTITUTION", "224.16.32.37", 12}),
            "{\n  \"robotID\": 12,\n  \"command\": \"SUBSTITUTION\",\n  \"targetTeam\": "
            "\"224.16.32.37\"\n}\0"s);
}

TEST(MessageFormat, OneNulAtTheEndOnly) {
  const std::string text = formatMessage({"", "224.16.32.1", 0});
  EXPECT_EQ(text.find('\0'), text.size() - 1);
  const auto parsed = nlohmann::json::parse(text.substr(0, text.size() - 1));
  EXPECT_EQ(parsed["command"], "");
}

TEST(MessageFormat, EscapesStrings) {
  const std::string text = formatMessage({"GOAL", "a\"b\\c\n", 0});
  const auto parsed = nlohmann::json::parse(text.substr(0, text.size() - 1));
  EXPECT_EQ(parsed["targetTeam"], "a\"b\\c\n");
}

}  // namespace
}  // namespace omni::refbox

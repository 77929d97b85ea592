// Logging: the tag and pattern of every line, level filtering, and the rate-limited helper
// driven by explicit times (no sleeping).

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <string>
#include <vector>

#include "frame/logging.hpp"
#include "frame_test_support.hpp"

namespace omni::frame {
namespace {

using std::chrono::seconds;

constexpr std::int64_t kMs = 1'000'000;

TEST(LogLevel, NamesRoundTripAndUnknownNamesAreRejected) {
  for (const LogLevel level : {LogLevel::Trace, LogLevel::Debug, LogLevel::Info, LogLevel::Warn,
                               LogLevel::Error, LogLevel::Off}) {
    EXPECT_EQ(parseLogLevel(toString(level)), level);
  }
  EXPECT_EQ(parseLogLevel("warning"), std::nullopt);
  EXPECT_EQ(parseLogLevel("WARN"), std::nullopt);
  EXPECT_EQ(parseLogLevel(""), std::nullopt);
}

TEST(LogTag, NamesProcessTeamAndRobotWhereTheyExist) {
  EXPECT_EQ(logTag({"tactics", 0, "attempto", 2}), "[tactics team 0 (attempto) robot 2]");
  EXPECT_EQ(logTag({"referee_bridge", 1, "", std::nullopt}), "[referee_bridge team 1]");
  EXPECT_EQ(logTag({"field_sim", std::nullopt, "", std::nullopt}), "[field_sim]");
}

TEST(ConfigureLogger, PatternCarriesTimeLevelAndTagAndLevelFilters) {
  test::CapturedLog captured;
  configureLogger(*captured.logger, {"tactics", 0, "100%", 2}, LogLevel::Warn);
  captured.logger->info("hidden");
  captured.logger->warn("dropped {} messages", 3);
  captured.logger->error("failed");
  const auto lines = captured.lines();
  ASSERT_EQ(lines.size(), 2u) << captured.text();
  // "[YYYY-MM-DD HH:MM:SS.mmm] " then level, tag and message.
  const std::string& line = lines[0];
  ASSERT_GT(line.size(), 26u) << line;
  const std::string stamp_shape = "[dddd-dd-dd dd:dd:dd.ddd] ";
  for (std::size_t i = 0; i < stamp_shape.size(); ++i) {
    if (stamp_shape[i] == 'd') {
      EXPECT_TRUE(line[i] >= '0' && line[i] <= '9') << line;
    } else {
      EXPECT_EQ(line[i], stamp_shape[i]) << line;
    }
  }
  EXPECT_EQ(line.substr(stamp_shape.size()),
            "[warning] [tactics team 0 (100%) robot 2] dropped 3 messages");
  EXPECT_NE(lines[1].find("[error] [tactics team 0 (100%) robot 2] failed"), std::string::npos)
      << lines[1];
}

TEST(ConfigureLogger, OffSilencesEverything) {
  test::CapturedLog captured;
  configureLogger(*captured.logger, {"tactics", 0, "", 1}, LogLevel::Off);
  captured.logger->error("not even errors");
  captured.logger->critical("nor this");
  EXPECT_EQ(captured.text(), "");
}

std::shared_ptr<spdlog::logger> messagesOnly(test::CapturedLog& captured) {
  captured.logger->set_pattern("%v");
  return captured.logger;
}

// A RateLimitedLog on a logger that keeps only the message text.
struct Limited {
  test::CapturedLog captured;
  RateLimitedLog log{messagesOnly(captured), "dropped {} malformed messages", seconds(5)};
};

TEST(RateLimitedLog, FirstOccurrenceAtOnceThenOneSummaryPerWindow) {
  Limited l;
  EXPECT_TRUE(l.log.record(0, "bad checksum"));
  // A 50 Hz stream of bad messages: every 20 ms for the rest of the window, nothing is logged.
  std::int64_t t = 0;
  int logged = 0;
  for (t = 20 * kMs; t < 5000 * kMs; t += 20 * kMs) logged += l.log.record(t, "bad checksum");
  EXPECT_EQ(logged, 0);
  EXPECT_EQ(l.log.pending(), 249u);
  // The first occurrence at the end of the window logs the count since the last line.
  EXPECT_TRUE(l.log.record(5000 * kMs, "short frame"));
  EXPECT_EQ(l.log.pending(), 0u);
  EXPECT_EQ(l.log.total(), 251u);
  EXPECT_EQ(l.captured.lines(),
            (std::vector<std::string>{
                "dropped 1 malformed messages: bad checksum (repeats are summarised every 5 s)",
                "dropped 250 malformed messages in the last 5 s (last: short frame)"}));
}

TEST(RateLimitedLog, ExactlyOneLinePerWindowOverManyWindows) {
  Limited l;
  int logged = 0;
  // 60 s of events every 10 ms: the first line at 0, then one per 5 s window.
  for (std::int64_t t = 0; t <= 60'000 * kMs; t += 10 * kMs) logged += l.log.record(t);
  EXPECT_EQ(logged, 13);
  const auto lines = l.captured.lines();
  ASSERT_EQ(lines.size(), 13u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i], "dropped 500 malformed messages in the last 5 s") << i;
  }
}

TEST(RateLimitedLog, FlushReportsABurstThatStopped) {
  Limited l;
  l.log.record(0);
  l.log.record(1000 * kMs);
  l.log.record(1500 * kMs);
  EXPECT_FALSE(l.log.flush(4999 * kMs));  // the window is not over
  EXPECT_TRUE(l.log.flush(6000 * kMs));
  EXPECT_FALSE(l.log.flush(20'000 * kMs));  // nothing pending
  EXPECT_EQ(l.captured.lines().back(), "dropped 2 malformed messages in the last 6 s");
  // After a quiet minute, the next one is logged at once, with the real span.
  EXPECT_TRUE(l.log.record(66'000 * kMs));
  EXPECT_EQ(l.captured.lines().back(), "dropped 1 malformed messages in the last 60 s");
}

TEST(RateLimitedLog, RejectsBadArguments) {
  test::CapturedLog captured;
  EXPECT_THROW(RateLimitedLog(nullptr, "x {}", seconds(1)), std::invalid_argument);
  EXPECT_THROW(RateLimitedLog(captured.logger, "no count", seconds(1)), std::invalid_argument);
  EXPECT_THROW(RateLimitedLog(captured.logger, "{} twice {}", seconds(1)), std::invalid_argument);
  EXPECT_THROW(RateLimitedLog(captured.logger, "x {}", seconds(0)), std::invalid_argument);
}

}  // namespace
}  // namespace omni::frame

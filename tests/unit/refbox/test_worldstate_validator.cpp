// The worldstate check as the real box does it: every required key with its type, nothing more;
// the NUL framing across reads; empty messages skipped; more than 100,000 characters without NUL
// discarded (one verdict) with the rest of that message skipped; junk never throws.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "worldstate_validator.hpp"

namespace omni::refbox {
namespace {

using namespace std::string_literals;

const std::string kValid =
    R"({"type":"worldstate","teamName":"omniteam","intention":"attack","ageMs":12,)"
    R"("robots":[{"id":1,"pose":[0.1,0.2,0.3]}],"balls":[],"obstacles":[]})";

std::string without(const std::string& key) {
  nlohmann::json doc = nlohmann::json::parse(kValid);
  doc.erase(key);
  return doc.dump();
}

std::string with(const std::string& key, const nlohmann::json& value) {
  nlohmann::json doc = nlohmann::json::parse(kValid);
  doc[key] = value;
  return doc.dump();
}

TEST(WorldstateValidator, AcceptsAValidMessage) {
  const WorldstateVerdict v = validateWorldstate(kValid);
  EXPECT_TRUE(v.ok) << v.reason;
  EXPECT_TRUE(v.reason.empty());
}

TEST(WorldstateValidator, AcceptsExtraKeysAndAnyKeyOrder) {
  EXPECT_TRUE(validateWorldstate(with("extra", {1, 2})).ok);
  EXPECT_TRUE(
      validateWorldstate(R"({"obstacles":[],"balls":[],"robots":[],"ageMs":0,"intention":"",)"
                         R"("teamName":"","type":"worldstate"})")
          .ok);
}

TEST(WorldstateValidator, EveryRequiredKeyIsChecked) {
  for (const char* key :
       {"type", "teamName", "intention", "ageMs", "robots", "balls", "obstacles"}) {
    const WorldstateVerdict v = validateWorldstate(without(key));
    EXPECT_FALSE(v.ok) << key;
    EXPECT_NE(v.reason.find(key), std::string::npos) << v.reason;
  }
}

TEST(WorldstateValidator, TypesAreChecked) {
  EXPECT_FALSE(validateWorldstate(with("type", "world")).ok);
  EXPECT_FALSE(validateWorldstate(with("type", 1)).ok);
  EXPECT_FALSE(validateWorldstate(with("ageMs", 12.5)).ok);
  EXPECT_FALSE(validateWorldstate(with("ageMs", "12")).ok);
  EXPECT_TRUE(validateWorldstate(with("ageMs", -3)).ok);
  EXPECT_FALSE(validateWorldstate(with("teamName", 5)).ok);
  EXPECT_FALSE(validateWorldstate(with("intention", nullptr)).ok);
  EXPECT_FALSE(validateWorldstate(with("robots", nlohmann::json::object())).ok);
  EXPECT_FALSE(validateWorldstate(with("balls", "[]")).ok);
  EXPECT_FALSE(validateWorldstate(with("obstacles", 0)).ok);
}

TEST(WorldstateValidator, MalformedInputNeverThrows) {
  const std::vector<std::string> junks = {"",
                                          "{",
                                          "[]",
                                          "null",
                                          "42",
                                          "{\"type\":\"worldstate\"",
                                          "\xff\xfe\x01garbage",
                                          kValid + "}",
                                          "{\"a\":1}{\"b\":2}"};
  for (const std::string& junk : junks) {
    WorldstateVerdict v;
    EXPECT_NO_THROW(v = validateWorldstate(junk));
    EXPECT_FALSE(v.ok) << junk;
  }
}

TEST(WorldstateValidator, DeepNestingIsRejectedWithoutCrashing) {
  const std::string deep =
      std::string(kMaxWorldstateChars / 2, '[') + std::string(kMaxWorldstateChars / 2, ']');
  EXPECT_FALSE(validateWorldstate(deep).ok);
}

TEST(WorldstateStream, SplitsAtNulAcrossReads) {
  WorldstateStream stream;
  const std::string both = kValid + '\0' + "{bad" + '\0';
  std::vector<WorldstateVerdict> verdicts;
  for (const char c : both) {
    for (WorldstateVerdict& v : stream.feed(std::string(1, c))) {
      verdicts.push_back(std::move(v));
    }
  }
  ASSERT_EQ(verdicts.size(), 2U);
  EXPECT_TRUE(verdicts[0].ok);
  EXPECT_FALSE(verdicts[1].ok);
  EXPECT_EQ(stream.buffered(), 0U);
}

TEST(WorldstateStream, SeveralMessagesInOneReadAndEmptyOnesSkipped) {
  WorldstateStream stream;
  const auto verdicts = stream.feed("\0\0"s + kValid + '\0' + '\0' + kValid + '\0' + "{\"ty");
  ASSERT_EQ(verdicts.size(), 2U);
  EXPECT_TRUE(verdicts[0].ok);
  EXPECT_TRUE(verdicts[1].ok);
  EXPECT_EQ(stream.buffered(), 4U);
}

TEST(WorldstateStream, DiscardsOverlongBufferAndSkipsToTheNextNul) {
  WorldstateStream stream;
  const std::string chunk(30000, 'x');
  std::vector<WorldstateVerdict> verdicts;
  for (int i = 0; i < 5; ++i) {
    for (WorldstateVerdict& v : stream.feed(chunk)) {
      verdicts.push_back(std::move(v));
    }
  }
  ASSERT_EQ(verdicts.size(), 1U);
  EXPECT_FALSE(verdicts[0].ok);
  EXPECT_NE(verdicts[0].reason.find("NUL"), std::string::npos);
  EXPECT_EQ(stream.buffered(), 0U);
  // The tail of the overlong message ends at its NUL; the next message is checked again.
  const auto after = stream.feed("tail of it"s + '\0' + kValid + '\0');
  ASSERT_EQ(after.size(), 1U);
  EXPECT_TRUE(after[0].ok);
}

TEST(WorldstateStream, OverlongMessageEndingInTheSameReadIsOneVerdict) {
  WorldstateStream stream;
  const auto verdicts =
      stream.feed(std::string(kMaxWorldstateChars + 1, ' ') + '\0' + kValid + '\0');
  ASSERT_EQ(verdicts.size(), 2U);
  EXPECT_FALSE(verdicts[0].ok);
  EXPECT_TRUE(verdicts[1].ok);
}

TEST(WorldstateStream, ExactlyTheLimitIsStillChecked) {
  WorldstateStream stream;
  std::string padded = kValid;
  padded.append(kMaxWorldstateChars - padded.size(), ' ');
  const auto verdicts = stream.feed(padded + '\0');
  ASSERT_EQ(verdicts.size(), 1U);
  EXPECT_TRUE(verdicts[0].ok);
}

}  // namespace
}  // namespace omni::refbox

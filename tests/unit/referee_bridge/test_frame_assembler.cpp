// FrameAssembler: NUL framing split at every byte, merged, oversize, empty frames.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "referee_bridge/frame_assembler.hpp"

namespace omni::referee_bridge {
namespace {

using namespace std::string_literals;

std::vector<std::string> drain(FrameAssembler& a) {
  std::vector<std::string> out;
  while (auto f = a.next()) out.push_back(*f);
  return out;
}

const std::string kPretty =
    "{\n  \"command\": \"KICKOFF\",\n  \"targetTeam\": \"224.16.32.127\"\n}";

TEST(FrameAssembler, OneMessageSplitAtEveryByteComesOutWhole) {
  const std::string stream = kPretty + '\0';
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    FrameAssembler a;
    a.feed(std::string_view(stream).substr(0, cut));
    a.feed(std::string_view(stream).substr(cut));
    EXPECT_EQ(drain(a), std::vector<std::string>{kPretty}) << "cut at " << cut;
  }
}

TEST(FrameAssembler, ByteByByte) {
  const std::string stream = "{\"command\":\"STOP\"}\0{\"command\":\"START\"}\0"s;
  FrameAssembler a;
  std::vector<std::string> frames;
  for (const char c : stream) {
    a.feed(std::string_view(&c, 1));
    for (auto& f : drain(a)) frames.push_back(f);
  }
  EXPECT_EQ(frames,
            (std::vector<std::string>{"{\"command\":\"STOP\"}", "{\"command\":\"START\"}"}));
}

TEST(FrameAssembler, SeveralMessagesInOneReadAndARestThatWaits) {
  FrameAssembler a;
  a.feed("a\0b\0c\0d"s);
  EXPECT_EQ(drain(a), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(a.buffered(), 1u);
  a.feed("e\0"s);
  EXPECT_EQ(drain(a), std::vector<std::string>{"de"});
}

TEST(FrameAssembler, EmptyFramesAreSkipped) {
  FrameAssembler a;
  a.feed("\0\0x\0\0"s);
  EXPECT_EQ(drain(a), std::vector<std::string>{"x"});
}

TEST(FrameAssembler, MoreThanTheLimitWithoutNulIsDiscardedWithItsTail) {
  FrameAssembler a;  // 100,000 bytes, as the RefBox
  a.feed(std::string(100'000, 'x'));
  EXPECT_EQ(a.oversize(), 0u);
  a.feed("y");  // 100,001 bytes without NUL
  EXPECT_EQ(a.oversize(), 1u);
  EXPECT_EQ(a.buffered(), 0u);
  a.feed(std::string(5000, 'z') + '\0' + "{\"command\":\"STOP\"}" + '\0');
  EXPECT_EQ(drain(a), std::vector<std::string>{"{\"command\":\"STOP\"}"});
  EXPECT_EQ(a.oversize(), 1u);
}

TEST(FrameAssembler, ExactlyTheLimitIsAFrame) {
  FrameAssembler a(10);
  a.feed(std::string(10, 'x') + '\0');
  EXPECT_EQ(drain(a), std::vector<std::string>{std::string(10, 'x')});
  a.feed(std::string(11, 'x') + '\0' + "ok" + '\0');
  EXPECT_EQ(drain(a), std::vector<std::string>{"ok"});
  EXPECT_EQ(a.oversize(), 1u);
}

TEST(FrameAssembler, ClearForgetsTheUnfinishedFrame) {
  FrameAssembler a;
  a.feed("{\"comm");
  a.clear();
  a.feed("and\":1}\0"s);
  EXPECT_EQ(drain(a), std::vector<std::string>{"and\":1}"});
}

TEST(FrameAssembler, RefusesAZeroLimit) { EXPECT_THROW(FrameAssembler(0), std::invalid_argument); }

}  // namespace
}  // namespace omni::referee_bridge

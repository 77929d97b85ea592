// LineAssembler: complete lines out of arbitrary chunks, every line ending, overlong garbage
// dropped and counted.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tmc200/line_assembler.hpp"

namespace omni::hw::tmc200 {
namespace {

std::vector<std::string> drain(LineAssembler& a) {
  std::vector<std::string> out;
  while (auto l = a.nextLine()) out.push_back(*l);
  return out;
}

const std::vector<std::string> kExpected = {"OK", "V 1 2 3\tC 4 5 6", "MODE 2"};

TEST(Tmc200LineAssembler, EveryLineEndingGivesOneLinePerAnswer) {
  for (const std::string end : {"\n", "\r\n", "\n\r", "\r"}) {
    LineAssembler a;
    std::string stream;
    for (const auto& l : kExpected) stream += l + end;
    a.feed(stream);
    EXPECT_EQ(drain(a), kExpected) << "line end of " << end.size() << " bytes";
    EXPECT_FALSE(a.hasPartialLine());
  }
}

TEST(Tmc200LineAssembler, ChunkBoundariesAnywhereGiveTheSameLines) {
  const std::string stream = "OK\n\rV 1 2 3\tC 4 5 6\r\nMODE 2\n";
  for (std::size_t cut1 = 0; cut1 <= stream.size(); ++cut1) {
    for (std::size_t cut2 = cut1; cut2 <= stream.size(); ++cut2) {
      LineAssembler a;
      a.feed(stream.substr(0, cut1));
      a.feed(stream.substr(cut1, cut2 - cut1));
      a.feed(stream.substr(cut2));
      ASSERT_EQ(drain(a), kExpected) << "cuts at " << cut1 << ", " << cut2;
    }
  }
  LineAssembler bytewise;
  for (char c : stream) bytewise.feed(std::string_view(&c, 1));
  EXPECT_EQ(drain(bytewise), kExpected);
}

TEST(Tmc200LineAssembler, AnUnfinishedLineWaitsForItsEnd) {
  LineAssembler a;
  a.feed("V 1 2");
  EXPECT_EQ(a.linesReady(), 0u);
  EXPECT_TRUE(a.hasPartialLine());
  a.feed(" 3\r");
  EXPECT_EQ(drain(a), std::vector<std::string>{"V 1 2 3"});
}

TEST(Tmc200LineAssembler, OverlongGarbageIsDroppedCountedAndTheNextLineSurvives) {
  LineAssembler a(16);
  const std::string garbage(100, 'x');
  a.feed(garbage);
  EXPECT_EQ(a.linesReady(), 0u);
  a.feed("still garbage\nOK\n");
  EXPECT_EQ(drain(a), std::vector<std::string>{"OK"});
  EXPECT_EQ(a.overlongLines(), 1u);
  EXPECT_EQ(a.droppedBytes(), garbage.size() + std::string("still garbage").size());
  // Exactly the maximum length is still a line.
  a.feed(std::string(16, 'y') + "\n");
  EXPECT_EQ(drain(a), std::vector<std::string>{std::string(16, 'y')});
  EXPECT_EQ(a.overlongLines(), 1u);
}

TEST(Tmc200LineAssembler, ClearForgetsBufferedBytes) {
  LineAssembler a;
  a.feed("OK\nV 1");
  a.clear();
  a.feed(" 2 3\nERR\n");
  EXPECT_EQ(drain(a), (std::vector<std::string>{" 2 3", "ERR"}));
}

TEST(Tmc200LineAssembler, RejectsAZeroMaximum) {
  EXPECT_THROW(LineAssembler(0), std::invalid_argument);
}

}  // namespace
}  // namespace omni::hw::tmc200

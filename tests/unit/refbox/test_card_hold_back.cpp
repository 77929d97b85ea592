// The hold-back of cards and repairs: held until the next game-state change and then sent just
// before it, in the order given; set pieces, goals and substitutions pass at once and release
// nothing; RESET discards what is held.

#include <gtest/gtest.h>

#include <vector>

#include "card_hold_back.hpp"

namespace omni::refbox {
namespace {

const OutgoingCommand kYellow{"YELLOW_CARD", "224.16.32.127", 3};
const OutgoingCommand kRed{"RED_CARD", "224.16.32.127:1", 0};
const OutgoingCommand kDouble{"DOUBLE_YELLOW", "224.16.32.127", 4};
const OutgoingCommand kRepair{"REPAIR", "224.16.32.127:1", 2};

TEST(CardHoldBack, CardsWaitForTheNextStateChangeAndGoBeforeIt) {
  CardHoldBack queue;
  EXPECT_TRUE(queue.submit(kYellow).empty());
  EXPECT_TRUE(queue.submit(kRepair).empty());
  EXPECT_EQ(queue.held().size(), 2U);
  const OutgoingCommand start{"START", "", 0};
  EXPECT_EQ(queue.submit(start), (std::vector<OutgoingCommand>{kYellow, kRepair, start}));
  EXPECT_TRUE(queue.held().empty());
}

TEST(CardHoldBack, EveryCardKindIsHeld) {
  CardHoldBack queue;
  for (const OutgoingCommand& m : {kYellow, kRed, kDouble, kRepair}) {
    EXPECT_TRUE(queue.submit(m).empty()) << m.command;
  }
  EXPECT_EQ(queue.held().size(), 4U);
}

TEST(CardHoldBack, OtherCommandsPassAndReleaseNothing) {
  CardHoldBack queue;
  queue.submit(kYellow);
  for (const char* name :
       {"KICKOFF", "FREEKICK", "GOAL", "SUBSTITUTION", "REPAIR_END", "DROP_BALL", "PARK", ""}) {
    const OutgoingCommand m{name, "224.16.32.127", 0};
    EXPECT_EQ(queue.submit(m), std::vector<OutgoingCommand>{m}) << name;
  }
  EXPECT_EQ(queue.held().size(), 1U);
}

TEST(CardHoldBack, EveryStateChangeReleases) {
  for (const char* name :
       {"START", "STOP", "FIRST_HALF", "SECOND_HALF", "FIRST_HALF_OVERTIME", "SECOND_HALF_OVERTIME",
        "HALF_TIME", "END_GAME", "END_PART", "GAMEOVER", "GAME_OVER"}) {
    CardHoldBack queue;
    queue.submit(kRed);
    const OutgoingCommand m{name, "", 0};
    EXPECT_EQ(queue.submit(m), (std::vector<OutgoingCommand>{kRed, m})) << name;
  }
}

TEST(CardHoldBack, ResetDiscardsWhatIsHeld) {
  CardHoldBack queue;
  queue.submit(kYellow);
  const OutgoingCommand reset{"RESET", "", 0};
  EXPECT_EQ(queue.submit(reset), std::vector<OutgoingCommand>{reset});
  EXPECT_TRUE(queue.held().empty());
  const OutgoingCommand stop{"STOP", "", 0};
  EXPECT_EQ(queue.submit(stop), std::vector<OutgoingCommand>{stop});
}

}  // namespace
}  // namespace omni::refbox

// The team table: the real file loads; a client's subnet names its team as the real box does
// (first three octets against UnicastAddr); loopback in both IP versions is LOCALHOST; junk
// addresses and bad tables are refused.

#include <gtest/gtest.h>

#include <stdexcept>

#include "team_table.hpp"

namespace omni::refbox {
namespace {

TeamTable realTable() { return TeamTable::load(OMNI_REFBOX_TEAMS_FILE); }

TEST(TeamTable, LoadsTheRealFile) { EXPECT_GT(realTable().size(), 50U); }

TEST(TeamTable, MapsASubnetToItsTeam) {
  const auto team = realTable().lookup("172.16.37.12");
  ASSERT_TRUE(team);
  EXPECT_EQ(team->multicast, "224.16.32.37");
  EXPECT_EQ(team->team, "Attempto Tubingen");
  EXPECT_EQ(team->short_name, "Attempto");
}

TEST(TeamTable, LoopbackIsLocalhostInEveryForm) {
  const TeamTable table = realTable();
  for (const char* address : {"127.0.0.1", "127.0.0.42", "::1", "::ffff:127.0.0.1"}) {
    const auto team = table.lookup(address);
    ASSERT_TRUE(team) << address;
    EXPECT_EQ(team->multicast, "224.16.32.127") << address;
    EXPECT_EQ(team->long_name, "LOCALHOST") << address;
  }
}

TEST(TeamTable, UnknownSubnetsAndJunkHaveNoTeam) {
  const TeamTable table = realTable();
  for (const char* address : {"10.0.0.1", "172.16.200.1", "", "127.0.0", "127.0.0.1.5",
                              "127.0.0.256", "a.b.c.d", "127.0.0.1 ", "fe80::1"}) {
    EXPECT_FALSE(table.lookup(address)) << "'" << address << "'";
  }
}

TEST(TeamTable, SubnetPattern) {
  EXPECT_EQ(subnetPattern("192.168.1.77"), "192.168.1.*");
  EXPECT_EQ(subnetPattern("0:0:0:0:0:0:0:1"), "127.0.0.*");
  EXPECT_EQ(subnetPattern("1.2.3"), "");
}

TEST(TeamTable, BadTablesAreRefused) {
  EXPECT_THROW(TeamTable::fromJson("{}"), std::invalid_argument);
  EXPECT_THROW(TeamTable::fromJson("[1]"), std::invalid_argument);
  EXPECT_THROW(TeamTable::fromJson(R"([{"UnicastAddr":"1.2.3.*"}])"), std::invalid_argument);
  EXPECT_THROW(TeamTable::fromJson("[{"), std::invalid_argument);
  EXPECT_THROW(TeamTable::load("/nonexistent/msl_teams.json"), std::runtime_error);
  const TeamTable one =
      TeamTable::fromJson(R"([{"UnicastAddr":"10.1.2.*","MulticastAddr":"224.16.32.9"}])");
  ASSERT_TRUE(one.lookup("10.1.2.3"));
  EXPECT_EQ(one.lookup("10.1.2.3")->multicast, "224.16.32.9");
}

TEST(TeamTable, ResolvesAnExplicitFileAsGiven) {
  EXPECT_EQ(resolveTeamsFile("/some/where.json"), "/some/where.json");
  EXPECT_FALSE(resolveTeamsFile().empty());
}

}  // namespace
}  // namespace omni::refbox

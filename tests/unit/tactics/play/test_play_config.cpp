// tactics.mode and the play keys: path mode stays the default, the play keys map onto
// PlayParams, the example config is accepted.

#include <gtest/gtest.h>

#include "../tactics_test_support.hpp"
#include "frame/cli.hpp"
#include "tactics/tactics_config.hpp"

namespace omni::tactics {
namespace {

frame::Config load(const std::vector<frame::ConfigOverride>& overrides) {
  return test_support::tacticsConfig("3", overrides);
}

TEST(PlayConfig, PathModeIsTheDefault) {
  EXPECT_EQ(modeFromConfig(load({})), TacticsMode::kPath);
  EXPECT_EQ(modeFromConfig(load({{"tactics.mode", "play"}})), TacticsMode::kPlay);
}

TEST(PlayConfig, PlayKeysMapOntoThePlayParams) {
  const frame::Config c = load({{"tactics.mode", "play"},
                                {"tactics.goalkeeper_id", "0"},
                                {"tactics.shoot_strength", "128"},
                                {"tactics.set_piece_distance", "3.5"},
                                {"tactics.role_hold", "1.5"},
                                {"tactics.base", "goalkeeper"},
                                {"tactics.rotation_gains", "[3.0, 0.1]"}});
  const play::PlayParams p = playParamsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
  EXPECT_EQ(p.robot, 3);
  EXPECT_EQ(p.goalkeeper_id, 0);
  EXPECT_EQ(p.shoot_strength, 128);
  EXPECT_DOUBLE_EQ(p.set_piece_distance, 3.5);
  EXPECT_EQ(p.role_hold_ns, 1'500'000'000);
  EXPECT_DOUBLE_EQ(p.geometry.wheel_distance, 0.21);
  EXPECT_DOUBLE_EQ(p.rotation_k1, 3.0);
  EXPECT_DOUBLE_EQ(p.rotation_k2, 0.1);
  const play::PlayParams d =
      playParamsFromConfig(load({}), frame::readFrameSettings(load({}), frame::ServiceScope::Robot));
  EXPECT_EQ(d.goalkeeper_id, 1);
  EXPECT_DOUBLE_EQ(d.set_piece_distance, 3.3);
  EXPECT_EQ(d.shoot_strength, 110);
}

TEST(PlayConfig, OutOfRangePlayKeysAreConfigErrors) {
  EXPECT_THROW(load({{"tactics.shoot_strength", "0"}}), frame::ConfigError);
  EXPECT_THROW(load({{"tactics.shoot_strength", "129"}}), frame::ConfigError);
  EXPECT_THROW(load({{"tactics.set_piece_distance", "2.5"}}), frame::ConfigError);
  EXPECT_THROW(load({{"tactics.mode", "match"}}), frame::ConfigError);
}

TEST(PlayConfig, TheExampleConfigIsAcceptedInPlayMode) {
  const frame::Config c = frame::serviceSchema(test_support::tacticsSpec())
                              .load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml",
                                    {{"tactics.mode", "play"}});
  EXPECT_EQ(modeFromConfig(c), TacticsMode::kPlay);
  EXPECT_NO_THROW(playParamsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot)));
}

}  // namespace
}  // namespace omni::tactics

// tactics' configuration section: the example config, the named and the CSV paths, and the
// mapping onto the follower's parameters.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "frame/cli.hpp"
#include "tactics/tactics_config.hpp"
#include "tactics_test_support.hpp"

namespace omni::tactics {
namespace {

using test_support::tacticsParams;
using test_support::tacticsSpec;

// A waypoint file in the test's temporary directory, removed afterwards.
class CsvFile {
 public:
  explicit CsvFile(const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("omni_tactics_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) +
               ".csv")) {
    std::ofstream(path_) << text;
  }
  ~CsvFile() { std::filesystem::remove(path_); }
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

TEST(TacticsConfig, TheExampleConfigIsAcceptedAndReadAsDocumented) {
  const frame::Config c = frame::serviceSchema(tacticsSpec())
                              .load(std::string(OMNI_SOURCE_DIR) + "/deploy/config/robot.yaml");
  const TacticsParams p =
      paramsFromConfig(c, frame::readFrameSettings(c, frame::ServiceScope::Robot));
  EXPECT_EQ(p.robot, 2);
  EXPECT_EQ(p.follower.method, core::TranslationMethod::kOrthogonalProjection);
  EXPECT_DOUBLE_EQ(p.follower.orthogonal_projection.gain, 2.5);
  EXPECT_DOUBLE_EQ(p.follower.rotation.k1, 4.15);
  EXPECT_DOUBLE_EQ(p.follower.rotation.k2, 0.2);
  frame::HealthStats health("tactics");
  EXPECT_NO_THROW(Tactics(p, health));
}

TEST(TacticsConfig, DefaultsAreTheThesisExperiment) {
  const TacticsParams p = tacticsParams({});
  ASSERT_TRUE(p.path);
  EXPECT_TRUE(p.path->closed());  // the eight
  EXPECT_NEAR(p.path->at(0.0).position.norm(), 0.0, 1e-12);
  EXPECT_EQ(p.follower.method, core::TranslationMethod::kOrthogonalProjection);
  EXPECT_DOUBLE_EQ(p.follower.orthogonal_projection.desired_speed, 1.0);
  EXPECT_EQ(p.follower.orientation, core::OrientationMode::kConstant);
  EXPECT_DOUBLE_EQ(p.follower.constant_orientation, 0.0);
  EXPECT_DOUBLE_EQ(p.geometry.wheel_distance, 0.195);
  EXPECT_DOUBLE_EQ(p.geometry.max_wheel_speed, 1.9);
  EXPECT_DOUBLE_EQ(p.follower.rotation.k1, kDefaultRotationK1);
  EXPECT_DOUBLE_EQ(p.follower.rotation.k2, kDefaultRotationK2);
  EXPECT_LT(kDefaultRotationK1 * kDefaultRotationK2, 1.0);
  // Everything else is core's (the thesis') default.
  const core::PathFollowerParams core_defaults{};
  EXPECT_DOUBLE_EQ(p.follower.orthogonal_projection.gain, core_defaults.orthogonal_projection.gain);
  EXPECT_DOUBLE_EQ(p.follower.virtual_vehicle.k2, core_defaults.virtual_vehicle.k2);
  EXPECT_DOUBLE_EQ(p.follower.curvature_orientation.coefficient,
                   core_defaults.curvature_orientation.coefficient);
}

TEST(TacticsConfig, KeysMapOntoTheFollower) {
  const TacticsParams p = tacticsParams({{"tactics.path", "circle"},
                                         {"tactics.controller", "vv"},
                                         {"tactics.speed", "1.5"},
                                         {"tactics.path_gain", "3"},
                                         {"tactics.rotation_gains", "[2, 0.5]"},
                                         {"tactics.orientation", "dynamic"},
                                         {"tactics.base", "goalkeeper"}});
  EXPECT_NEAR(p.path->length(), 2.0 * 3.141592653589793, 1e-9);
  EXPECT_EQ(p.follower.method, core::TranslationMethod::kVirtualVehicle);
  EXPECT_DOUBLE_EQ(p.follower.virtual_vehicle.desired_speed, 1.5);
  EXPECT_DOUBLE_EQ(p.follower.virtual_vehicle.k1, 3.0);
  EXPECT_DOUBLE_EQ(p.follower.rotation.k1, 2.0);
  EXPECT_DOUBLE_EQ(p.follower.rotation.k2, 0.5);
  EXPECT_EQ(p.follower.orientation, core::OrientationMode::kCurvature);
  EXPECT_DOUBLE_EQ(p.geometry.wheel_distance, 0.21);
  EXPECT_DOUBLE_EQ(
      tacticsParams({{"tactics.orientation_angle", "1.2"}}).follower.constant_orientation, 1.2);
}

TEST(TacticsConfig, APathFileIsReadAsAPolyline) {
  const CsvFile csv("x,y\n0,0\n1,0\n1,1\n");
  const TacticsParams open = tacticsParams({{"tactics.path_file", csv.path()}});
  EXPECT_FALSE(open.path->closed());
  EXPECT_NEAR((open.path->at(0.0).position - core::Vec2(0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((open.path->at(open.path->length()).position - core::Vec2(1, 1)).norm(), 0.0, 1e-9);
  const TacticsParams closed =
      tacticsParams({{"tactics.path_file", csv.path()}, {"tactics.path_closed", "true"}});
  EXPECT_TRUE(closed.path->closed());
}

TEST(TacticsConfig, PathFileProblemsAreConfigErrors) {
  EXPECT_THROW(tacticsParams({{"tactics.path_file", "/nonexistent/omni/path.csv"}}),
               frame::ConfigError);
  const CsvFile bad("x,y\n0,0\n1,zero\n");
  try {
    tacticsParams({{"tactics.path_file", bad.path()}});
    FAIL() << "no ConfigError";
  } catch (const frame::ConfigError& e) {
    EXPECT_EQ(e.key(), "tactics.path_file");
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  const CsvFile good("0,0\n2,0\n");
  EXPECT_THROW(tacticsParams({{"tactics.path_file", good.path()}, {"tactics.path", "line"}}),
               frame::ConfigError);
}

TEST(TacticsConfig, BadValuesAreConfigErrors) {
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"tactics.path", "spiral"},
           {"tactics.controller", "xx"},
           {"tactics.speed", "3"},
           {"tactics.rotation_gains", "[4.15, 0.01]"},  // below the stability bound
           {"tactics.rotation_gains", "[0, 3]"},
           {"tactics.orientation", "free"},
           {"tactics.orientation_angle", "4"}}) {
    EXPECT_THROW(tacticsParams({{key, value}}), frame::ConfigError) << key << "=" << value;
  }
}

}  // namespace
}  // namespace omni::tactics

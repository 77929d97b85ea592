#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/paths/path_factory.hpp"

namespace omni::core {
namespace {

TEST(PathFactory, BuildsEveryNamedPath) {
  const auto eight = makeNamedPath("eight");
  EXPECT_TRUE(eight->closed());
  EXPECT_NEAR(eight->at(eight->length() / 4).position.y(), 1.2, 1e-9);
  for (const char* name : {"eight-dribbling", "eight-1.0"}) {
    const auto small = makeNamedPath(name);
    EXPECT_NEAR(small->at(small->length() / 4).position.y(), 1.0, 1e-9) << name;
  }
  const auto sine = makeNamedPath("sinusoid");
  EXPECT_FALSE(sine->closed());
  EXPECT_NEAR(sine->at(sine->length()).position.x(), 2 * std::numbers::pi / 3, 1e-9);
  const auto circle = makeNamedPath("circle");
  EXPECT_NEAR(circle->length(), 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(circle->at(0.3).curvature, 1.0, 1e-12);
  const auto line = makeNamedPath("line");
  EXPECT_NEAR(line->length(), 4.0, 1e-12);
}

TEST(PathFactory, UnknownNameListsTheValidOnes) {
  try {
    makeNamedPath("figure-eight");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("figure-eight"), std::string::npos) << msg;
    for (const char* name : {"eight", "eight-dribbling", "eight-1.0", "sinusoid", "circle", "line"}) {
      EXPECT_NE(msg.find(name), std::string::npos) << name << " missing in: " << msg;
    }
  }
  EXPECT_THROW(makeNamedPath(""), std::invalid_argument);
  EXPECT_THROW(makeNamedPath("Eight"), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/paths/waypoints_csv.hpp"

namespace omni::core {
namespace {

// The message of the std::invalid_argument thrown for `text`, or "" when none is thrown.
std::string errorOf(const std::string& text) {
  try {
    parseWaypointsCsv(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(WaypointsCsv, ParsesRowsWithHeaderCommentsAndMixedSeparators) {
  const std::string text =
      "# recorded in the lab\n"
      "x, y\n"
      "0,0\n"
      "\n"
      "  1.5 , -2  \n"
      "3;4e-1\n"
      "+5\t6   # trailing comment\n"
      "-7.25 8\r\n"
      "   # indented comment\n";
  const std::vector<Vec2> pts = parseWaypointsCsv(text);
  const std::vector<Vec2> expected = {{0, 0}, {1.5, -2}, {3, 0.4}, {5, 6}, {-7.25, 8}};
  ASSERT_EQ(pts.size(), expected.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(pts[i], expected[i]) << i;
  }
}

TEST(WaypointsCsv, HeaderIsOptionalAndEmptyTextGivesNoPoints) {
  EXPECT_EQ(parseWaypointsCsv("1,2\n3,4").size(), 2u);  // no header, no final newline
  EXPECT_TRUE(parseWaypointsCsv("").empty());
  EXPECT_TRUE(parseWaypointsCsv("# only a comment\n\n").empty());
  EXPECT_TRUE(parseWaypointsCsv("x,y\n").empty());
}

TEST(WaypointsCsv, NonNumericFieldNamesLineAndColumn) {
  const std::string e = errorOf("x,y\n0,0\n1,abc\n");
  EXPECT_TRUE(contains(e, "line 3")) << e;
  EXPECT_TRUE(contains(e, "number for y")) << e;
  EXPECT_TRUE(contains(e, "'abc'")) << e;
  EXPECT_TRUE(contains(errorOf("1,2\n1.5.2,3\n"), "line 2"));
  EXPECT_TRUE(contains(errorOf("1,2\n12abc,3\n"), "number for x"));
  // A header is only accepted first: a later text row is an error.
  EXPECT_TRUE(contains(errorOf("1,2\nx,y\n"), "line 2"));
  // A first row with one numeric field is data, not a header.
  EXPECT_TRUE(contains(errorOf("x,1\n"), "line 1"));
}

TEST(WaypointsCsv, WrongFieldCountNamesLine) {
  const std::string one = errorOf("0,0\n\n5\n");
  EXPECT_TRUE(contains(one, "line 3")) << one;
  EXPECT_TRUE(contains(one, "expected 2 fields")) << one;
  EXPECT_TRUE(contains(one, "got 1")) << one;
  EXPECT_TRUE(contains(errorOf("1,2,3\n"), "got 3"));
  EXPECT_TRUE(contains(errorOf("1 2 3\n"), "got 3"));
  const std::string empty_field = errorOf("0,0\n1,\n");
  EXPECT_TRUE(contains(empty_field, "line 2")) << empty_field;
  EXPECT_TRUE(contains(empty_field, "number for y")) << empty_field;
}

TEST(WaypointsCsv, NonFiniteAndOutOfRangeValuesNameLine) {
  for (const std::string bad : {"nan,1", "1,inf", "-inf,0", "1,NaN", "infinity,2"}) {
    const std::string e = errorOf("0,0\n" + bad + "\n");
    EXPECT_TRUE(contains(e, "line 2")) << bad << ": " << e;
    EXPECT_TRUE(contains(e, "finite")) << bad << ": " << e;
  }
  const std::string big = errorOf("1e999,0\n");
  EXPECT_TRUE(contains(big, "line 1")) << big;
  EXPECT_TRUE(contains(big, "out of range")) << big;
}

TEST(WaypointsCsv, MakesAPolylineThroughThePoints) {
  const auto path = makePolylineFromCsv("x,y\n0,0\n3,0\n3,4\n");
  EXPECT_NEAR(path->length(), 7.0, 1e-12);
  EXPECT_FALSE(path->closed());
  const auto loop = makePolylineFromCsv("0,0\n3,0\n3,4\n", true, {5, 0.5});
  EXPECT_NEAR(loop->length(), 12.0, 1e-12);
  EXPECT_THROW(makePolylineFromCsv("x,y\n1,1\n"), std::invalid_argument);
}

}  // namespace
}  // namespace omni::core

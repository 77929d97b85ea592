#pragma once
// Waypoint lists as text: "x,y" rows, for hand-written or recorded reference paths. The caller
// reads the file; this only parses its contents.

#include <memory>
#include <string_view>
#include <vector>

#include "core/paths/polyline_path.hpp"

namespace omni::core {

/// Parses one waypoint per line as two numbers x and y [m], separated by ',' or ';' or by
/// whitespace, spaces around fields allowed. Blank lines and everything from '#' to the end of
/// a line are ignored; the first remaining line is skipped as a header when none of its fields
/// is a number (e.g. "x,y"). Throws std::invalid_argument naming the 1-based line number and
/// what was expected for a line that has not exactly two fields, an empty or non-numeric field,
/// or a value that is out of range, NaN or infinite. Text without rows gives an empty list.
std::vector<Vec2> parseWaypointsCsv(std::string_view text);

/// A PolylinePath through the waypoints parsed from `text` (see parseWaypointsCsv and
/// PolylinePath for what is rejected).
std::unique_ptr<Path> makePolylineFromCsv(std::string_view text, bool closed = false,
                                          PolylineSmoothing smoothing = {});

}  // namespace omni::core

#include "core/paths/waypoints_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>

namespace omni::core {
namespace {

constexpr std::string_view kSpace = " \t\r\f\v";

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(kSpace);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpace) - b + 1);
}

// Fields of one row: split at ',' or ';' when the row has one, else at runs of whitespace.
std::vector<std::string_view> splitFields(std::string_view row) {
  std::vector<std::string_view> fields;
  if (row.find_first_of(",;") != std::string_view::npos) {
    std::size_t start = 0;
    while (true) {
      const auto sep = row.find_first_of(",;", start);
      fields.push_back(trim(row.substr(start, sep - start)));
      if (sep == std::string_view::npos) break;
      start = sep + 1;
    }
  } else {
    std::size_t start = row.find_first_not_of(kSpace);
    while (start != std::string_view::npos) {
      const auto end = row.find_first_of(kSpace, start);
      fields.push_back(row.substr(start, end - start));
      start = row.find_first_not_of(kSpace, end);
    }
  }
  return fields;
}

enum class NumberStatus { kOk, kNotANumber, kOutOfRange };

NumberStatus parseNumber(std::string_view field, double& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);  // from_chars rejects '+'
  if (field.empty()) return NumberStatus::kNotANumber;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc() || end != field.data() + field.size()) return NumberStatus::kNotANumber;
  return NumberStatus::kOk;
}

[[noreturn]] void fail(std::size_t line, const std::string& what) {
  throw std::invalid_argument("waypoint CSV, line " + std::to_string(line) + ": " + what);
}

}  // namespace

std::vector<Vec2> parseWaypointsCsv(std::string_view text) {
  constexpr std::array<const char*, 2> kColumn = {"x", "y"};
  std::vector<Vec2> points;
  bool first_row = true;
  std::size_t line = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const auto eol = text.find('\n', pos);
    std::string_view row = text.substr(pos, eol == std::string_view::npos ? eol : eol - pos);
    pos = eol == std::string_view::npos ? text.size() + 1 : eol + 1;
    ++line;
    row = trim(row.substr(0, row.find('#')));
    if (row.empty()) continue;

    const std::vector<std::string_view> fields = splitFields(row);
    const bool header_row = first_row;
    first_row = false;
    if (header_row) {
      bool any_number = false;
      for (const auto f : fields) {
        double v = 0.0;
        any_number = any_number || parseNumber(f, v) != NumberStatus::kNotANumber;
      }
      if (!any_number) continue;
    }
    if (fields.size() != 2) {
      fail(line, "expected 2 fields \"x,y\", got " + std::to_string(fields.size()) + " in '" +
                     std::string(row) + "'");
    }
    Vec2 p;
    for (int c = 0; c < 2; ++c) {
      const std::string field(fields[static_cast<std::size_t>(c)]);
      double v = 0.0;
      switch (parseNumber(fields[static_cast<std::size_t>(c)], v)) {
        case NumberStatus::kNotANumber:
          fail(line, std::string("expected a number for ") + kColumn[static_cast<std::size_t>(c)] + ", got '" + field + "'");
        case NumberStatus::kOutOfRange:
          fail(line, std::string("value of ") + kColumn[static_cast<std::size_t>(c)] + " is out of range: '" + field + "'");
        case NumberStatus::kOk:
          break;
      }
      if (!std::isfinite(v)) {
        fail(line, std::string("expected a finite number for ") + kColumn[static_cast<std::size_t>(c)] + ", got '" +
                       field + "'");
      }
      p[c] = v;
    }
    points.push_back(p);
  }
  return points;
}

std::unique_ptr<Path> makePolylineFromCsv(std::string_view text, bool closed,
                                          PolylineSmoothing smoothing) {
  return std::make_unique<PolylinePath>(parseWaypointsCsv(text), closed, smoothing);
}

}  // namespace omni::core

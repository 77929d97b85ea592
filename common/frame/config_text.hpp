#pragma once
// Text helpers of the config messages (internal to omni_frame): how numbers and offending
// values are printed and how the "did you mean" suggestion is found.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace omni::frame::detail {

/// The shortest text that reads back as `v`: 5 → "5", 0.1 → "0.1", 1e-07 → "1e-07".
std::string formatNumber(double v);

/// `text` made safe for a one-line message: control characters as escapes, cut after
/// `max_chars` with "...".
std::string oneLine(std::string_view text, std::size_t max_chars = 60);

/// A scalar as it appears after "got": numbers and true/false bare, anything else in single
/// quotes ("got -3", "got 'xx'").
std::string describeScalar(std::string_view text);

/// Parses a whole decimal number (optional sign, no surrounding space); nullopt if `text` is
/// not one or is not finite.
std::optional<double> parseDouble(std::string_view text);
/// Parses a whole decimal integer that fits int64 (optional sign); nullopt otherwise.
std::optional<long long> parseInteger(std::string_view text);
/// true/True/TRUE or false/False/FALSE; nullopt for anything else (no yes/no/on/off).
std::optional<bool> parseBool(std::string_view text);

/// Optimal-string-alignment distance (insertions, deletions, substitutions and transpositions
/// of neighbours count one each), case-insensitive.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `name` if it is close enough to be the intended one (at most a
/// third of the name's letters wrong, at least one allowed); the first on ties.
std::optional<std::string> closestName(std::string_view name,
                                       const std::vector<std::string>& candidates);

}  // namespace omni::frame::detail

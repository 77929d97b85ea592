#pragma once
// The checks that turn one raw value (from the YAML file or from a --set override) into a typed
// ConfigValue, or into the one-line ConfigError that says what was expected (internal to
// omni_frame). Raw values carry no YAML types, so the file and the command line are checked
// by the same code.

#include <optional>
#include <string>
#include <vector>

#include "frame/config.hpp"

namespace omni::frame::detail {

/// A value as read, before its key's type is applied.
struct RawValue {
  enum class Kind { Null, Scalar, List, Map };
  Kind kind = Kind::Null;
  std::string text;             ///< Scalar: the text as written (quotes removed by YAML)
  std::vector<RawValue> items;  ///< List: the elements
  std::optional<int> line;      ///< 1-based line of the value, where known
};

/// Where a value came from, for the message: source, line, key path.
struct ValueSite {
  std::string source;
  std::optional<int> line;
  std::string key;
};

/// What follows "got" for a raw value: "nothing", "-3", "'xx'", "a list", "a section".
std::string describeRaw(const RawValue& raw);

/// `raw` as a value of `spec`'s type within its constraints; throws ConfigError at `site`
/// ("<key>: expected <expectation>, got <raw>"); list elements are reported as "<key>[i]".
ConfigValue validateValue(const KeySpec& spec, const RawValue& raw, const ValueSite& site);

/// A validated value as text: true, 3, 0.25, realtime, [1, 2.5].
std::string formatValue(const ConfigValue& value);

}  // namespace omni::frame::detail

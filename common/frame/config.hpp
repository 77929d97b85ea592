#pragma once
// Schema-driven, validated YAML configuration for the stack's processes.
//
// A service declares every key it reads (path, type, range or allowed values, default or
// required, a one-line description) in a ConfigSchema and gets back a Config of typed, validated
// values. Values merge in the order defaults < config file < command-line overrides
// (`--set key=value`); the file and the overrides go through the same checks. Anything the user
// has to fix is a ConfigError whose message is ONE line naming the source (file, file:line or the
// command-line option), the key path and what was expected, e.g.
//
//   robot.yaml:12: tactics.controller: expected one of op|vv, got 'xx'
//   robot.yaml:14: tactics.max_speed: expected a number in [0.1, 5], got -3
//   robot.yaml:9: tactics.contoller: unknown key 'contoller' (did you mean 'controller'?)
//   --set: tactics.max_speed: expected a number in [0.1, 5], got 'fast'
//   robot.yaml:7: malformed YAML: illegal map value (column 3)
//
// Keys are nested by dots: "tactics.controller" is the key `controller` in the YAML map
// `tactics`. Unknown keys are rejected (with the closest known name as a suggestion); so are
// duplicate keys. A section declared with skipSection() belongs to another program and is
// accepted without being read, so several processes can share one file.
//
// Mistakes of the schema's author (a malformed path, a default outside its own range, reading a
// key with the wrong type) are std::logic_error: they are bugs, not configuration problems.
//
//   omni::frame::ConfigSchema schema;
//   schema.choice("tactics.controller", {"op", "vv"},
//                 "path following: orthogonal projection or virtual vehicle").defaults("op");
//   schema.number("tactics.max_speed", "desired speed v_d [m/s]").range(0.1, 5).defaults(1.0);
//   schema.integer("robot", "the robot's number in its team");   // no default: required
//   omni::frame::Config config = schema.load("robot.yaml", {{"tactics.controller", "vv"}});
//   const double v_d = config.get<double>("tactics.max_speed");
//   const auto tactics = config.section("tactics");
//   if (tactics.get<std::string>("controller") == "vv") { ... }

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace omni::frame {

/// The types a configuration key can have. Enum is a string restricted to a list of values;
/// DoubleList is a YAML list of numbers (`[1, 2.5]` or a block list).
enum class ValueType { Bool, Int, Double, String, Enum, DoubleList };

/// "bool", "int", "double", "string", "enum" or "list of double".
std::string_view toString(ValueType type);

/// A validated value as stored: Bool → bool, Int → int64, Double → double, String and Enum →
/// string, DoubleList → vector<double>.
using ConfigValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

/// A problem in the configuration the user has to fix. what() is one line:
/// "<source>[:<line>]: [<key>: ]<problem>", where source is the file as given on the command
/// line, "(no config file)", or the option that carried the value ("--set", "--robot", ...).
class ConfigError : public std::runtime_error {
 public:
  /// `line` is 1-based; `key` may be empty when the problem is not about one key.
  ConfigError(std::string source, std::optional<int> line, std::string key, std::string problem);

  const std::string& source() const noexcept { return source_; }
  std::optional<int> line() const noexcept { return line_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string source_;
  std::optional<int> line_;
  std::string key_;
  std::string problem_;
};

/// One command-line override of a key. `source` names it in error messages and in
/// Config::origin() ("--set", or "--team"/"--robot" for the options that are sugar for one).
struct ConfigOverride {
  std::string key;
  std::string value;
  std::string source = "--set";
};

/// Splits "key=value" at the first '='. The value is taken literally (no quotes are removed);
/// for a list key it is read as a YAML flow list, e.g. "tactics.gains=[1, 2, 3]". Throws
/// ConfigError (source `source`) when there is no '=' or the key is empty.
ConfigOverride parseOverride(std::string_view text, std::string source = "--set");

/// One declared key: what it holds, its constraints, its default. Returned by the ConfigSchema
/// declaration functions as a builder; the setters throw std::logic_error for constraints that
/// do not fit the key's type. A key without a default is required unless optional() is called.
class KeySpec {
 public:
  /// Inclusive bounds for Int, Double and the elements of DoubleList (Int bounds must be whole).
  KeySpec& range(double min, double max);
  KeySpec& atLeast(double min);
  KeySpec& atMost(double max);
  /// Exact number of elements of a DoubleList.
  KeySpec& length(std::size_t n);
  /// Inclusive bounds on the number of elements of a DoubleList.
  KeySpec& length(std::size_t min, std::size_t max);

  /// The value used when neither the file nor an override sets the key. The type must match
  /// the key (an int default is fine for a Double key). Checked against the constraints when
  /// the schema loads (std::logic_error if it violates them).
  KeySpec& defaults(bool value);
  KeySpec& defaults(int value);
  KeySpec& defaults(std::int64_t value);
  KeySpec& defaults(double value);
  KeySpec& defaults(const char* value);
  KeySpec& defaults(std::string value);
  KeySpec& defaults(std::vector<double> value);
  /// The key must be given (the default state of a key without a default).
  KeySpec& required();
  /// The key may be absent; Config::has() then says false and Config::find() returns nullopt.
  KeySpec& optional();

  const std::string& path() const noexcept { return path_; }
  ValueType type() const noexcept { return type_; }
  const std::string& description() const noexcept { return description_; }
  /// The allowed values of an Enum key, in declaration order.
  const std::vector<std::string>& allowed() const noexcept { return allowed_; }
  const std::optional<ConfigValue>& defaultValue() const noexcept { return default_; }
  bool isRequired() const noexcept { return presence_ == Presence::Required; }
  /// What a valid value looks like, as used in messages: "an integer in [1, 8]",
  /// "one of op|vv", "a list of 3 numbers >= 0", "true or false", ...
  std::string expectation() const;
  /// The same for one element of a DoubleList: "a number >= 0".
  std::string elementExpectation() const;
  /// Whether `value` has this key's type and satisfies its constraints.
  bool accepts(const ConfigValue& value) const;
  /// Whether a number (an Int or Double value, a DoubleList element) is within the bounds.
  bool inRange(double v) const;
  /// Whether a DoubleList of `n` elements has an allowed length.
  bool acceptsLength(std::size_t n) const;

 private:
  friend class ConfigSchema;
  enum class Presence { Required, Optional, Defaulted };
  KeySpec(std::string path, ValueType type, std::string description);
  void requireType(std::initializer_list<ValueType> types, std::string_view what) const;
  void setBound(std::optional<double>& bound, double v, std::string_view what);

  std::string path_;
  ValueType type_;
  std::string description_;
  std::vector<std::string> allowed_;
  std::optional<double> min_, max_;
  std::optional<std::size_t> min_length_, max_length_;
  std::optional<ConfigValue> default_;
  Presence presence_ = Presence::Required;
};

class Config;

/// The types Config::get can return: bool, int, int64_t, double, std::string (String and Enum
/// keys) and std::vector<double>.
template <class T>
concept ConfigType =
    std::same_as<T, bool> || std::same_as<T, int> || std::same_as<T, std::int64_t> ||
    std::same_as<T, double> || std::same_as<T, std::string> || std::same_as<T, std::vector<double>>;

/// A view of the keys under one section of a Config ("tactics"); keys are relative to it.
/// Refers to the Config it came from, which must outlive it.
class ConfigSection {
 public:
  ConfigSection(const Config& config, std::string path);

  template <ConfigType T>
  T get(std::string_view key) const;
  template <ConfigType T>
  std::optional<T> find(std::string_view key) const;
  bool has(std::string_view key) const;
  ConfigSection section(std::string_view key) const;
  /// The full path of `key`, e.g. "tactics.controller".
  std::string path(std::string_view key) const;

 private:
  const Config* config_;
  std::string prefix_;
};

/// The validated, merged configuration of one process: every declared key with its value (or
/// none, for an absent optional key) and where the value came from.
class Config {
 public:
  /// The value of a declared key. Throws std::logic_error if the key is not declared, is absent
  /// (an optional key: use find), or T does not fit its type (get<int> of an Int key whose
  /// value does not fit an int is std::out_of_range).
  template <ConfigType T>
  T get(std::string_view path) const;
  /// The value, or nullopt if the key is absent; std::logic_error as get for the rest.
  template <ConfigType T>
  std::optional<T> find(std::string_view path) const;
  /// Whether the declared key has a value; std::logic_error for an undeclared key.
  bool has(std::string_view path) const;
  /// Where the value came from: "default", "<file>:<line>", "--set", ... ("" when absent).
  const std::string& origin(std::string_view path) const;
  /// The declaration of a key; std::logic_error for an undeclared key.
  const KeySpec& spec(std::string_view path) const;
  /// The keys under `path` (which need not be declared as such).
  ConfigSection section(std::string_view path) const;
  /// Every declared key, in declaration order.
  std::vector<std::string> keys() const;
  /// The config file as given, or "(no config file)".
  const std::string& source() const noexcept { return source_; }
  /// The effective configuration as nested YAML that loads back through the same schema, each
  /// value followed by a comment with its origin and description (for --print-config).
  std::string toYaml() const;

 private:
  friend class ConfigSchema;
  struct Entry {
    KeySpec spec;
    std::optional<ConfigValue> value;
    std::string origin;
  };
  const Entry& entry(std::string_view path) const;

  std::string source_;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

/// The declared keys of one process and the loader that validates a file against them.
/// The declaration functions take the key path ("section.key": lowercase letters, digits and
/// '_', components joined by '.') and a one-line description, and throw std::logic_error for a
/// malformed or duplicate path, a key inside a declared key or skipped section, or an empty or
/// multi-line description.
class ConfigSchema {
 public:
  KeySpec& flag(std::string path, std::string description);
  KeySpec& integer(std::string path, std::string description);
  KeySpec& number(std::string path, std::string description);
  KeySpec& text(std::string path, std::string description);
  /// A string restricted to `allowed` (non-empty, no duplicates).
  KeySpec& choice(std::string path, std::vector<std::string> allowed, std::string description);
  KeySpec& numbers(std::string path, std::string description);
  /// A section that another program reads: accepted in the file and by overrides, not checked.
  void skipSection(std::string path);

  /// Whether `path` is a declared key, the section of one, or a skipped section.
  bool declares(std::string_view path) const;
  const std::deque<KeySpec>& keySpecs() const noexcept { return keys_; }

  /// Reads and validates `file`, then applies `overrides` in order. Throws ConfigError for an
  /// unreadable or malformed file, an unknown, duplicate or invalid key, or a missing required
  /// key; std::logic_error for a default that violates its own key's constraints.
  Config load(const std::filesystem::path& file,
              const std::vector<ConfigOverride>& overrides = {}) const;
  /// The same for YAML text; `source` names it in messages (e.g. the file it came from).
  Config parse(std::string_view yaml, std::string source,
               const std::vector<ConfigOverride>& overrides = {}) const;
  /// Defaults and overrides only, for a process started without a config file.
  Config defaults(const std::vector<ConfigOverride>& overrides = {}) const;

 private:
  KeySpec& add(std::string path, ValueType type, std::string description);
  const KeySpec* find(std::string_view path) const;
  bool isSection(std::string_view path) const;
  bool isSkipped(std::string_view path) const;
  /// The names directly under `section` ("" = top level), in declaration order.
  std::vector<std::string> children(std::string_view section) const;
  struct Loader;

  std::deque<KeySpec> keys_;
  std::vector<std::string> skipped_;
};

/// A section path and a key joined: "prefix.key", or "key" when prefix is empty.
std::string joinKey(std::string_view prefix, std::string_view key);

template <ConfigType T>
T ConfigSection::get(std::string_view key) const {
  return config_->get<T>(path(key));
}
template <ConfigType T>
std::optional<T> ConfigSection::find(std::string_view key) const {
  return config_->find<T>(path(key));
}

}  // namespace omni::frame

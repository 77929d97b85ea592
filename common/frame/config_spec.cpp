// KeySpec (what one key holds and allows), ConfigError and the override syntax.

#include <algorithm>
#include <cmath>
#include <limits>

#include "frame/config.hpp"
#include "frame/config_text.hpp"

namespace omni::frame {

using detail::formatNumber;
using detail::oneLine;

namespace {

constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();

std::string composeMessage(const std::string& source, std::optional<int> line,
                           const std::string& key, const std::string& problem) {
  std::string out = oneLine(source, kUnlimited);
  if (line) out += ":" + std::to_string(*line);
  out += ": ";
  if (!key.empty()) out += oneLine(key, kUnlimited) + ": ";
  return out + oneLine(problem, kUnlimited);
}

}  // namespace

std::string_view toString(ValueType type) {
  switch (type) {
    case ValueType::Bool:
      return "bool";
    case ValueType::Int:
      return "int";
    case ValueType::Double:
      return "double";
    case ValueType::String:
      return "string";
    case ValueType::Enum:
      return "enum";
    case ValueType::DoubleList:
      return "list of double";
  }
  return "unknown";
}

ConfigError::ConfigError(std::string source, std::optional<int> line, std::string key,
                         std::string problem)
    : std::runtime_error(composeMessage(source, line, key, problem)),
      source_(std::move(source)),
      line_(line),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

ConfigOverride parseOverride(std::string_view text, std::string source) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw ConfigError(std::move(source), std::nullopt, "",
                      "'" + oneLine(text) + "' is not of the form key=value");
  }
  if (eq == 0) {
    throw ConfigError(std::move(source), std::nullopt, "",
                      "'" + oneLine(text) + "' has no key before '='");
  }
  return ConfigOverride{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1)),
                        std::move(source)};
}

std::string joinKey(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  std::string out(prefix);
  out += '.';
  out += key;
  return out;
}

KeySpec::KeySpec(std::string path, ValueType type, std::string description)
    : path_(std::move(path)), type_(type), description_(std::move(description)) {}

void KeySpec::requireType(std::initializer_list<ValueType> types, std::string_view what) const {
  if (std::find(types.begin(), types.end(), type_) == types.end()) {
    throw std::logic_error("config schema: " + path_ + ": " + std::string(what) +
                           " does not apply to a " + std::string(toString(type_)) + " key");
  }
}

void KeySpec::setBound(std::optional<double>& bound, double v, std::string_view what) {
  requireType({ValueType::Int, ValueType::Double, ValueType::DoubleList}, what);
  if (!std::isfinite(v)) {
    throw std::logic_error("config schema: " + path_ + ": " + std::string(what) +
                           " needs a finite bound");
  }
  if (type_ == ValueType::Int && std::trunc(v) != v) {
    throw std::logic_error("config schema: " + path_ + ": " + std::string(what) +
                           " of an integer key needs a whole bound, not " + formatNumber(v));
  }
  bound = v;
  if (min_ && max_ && *min_ > *max_) {
    throw std::logic_error("config schema: " + path_ + ": empty range [" + formatNumber(*min_) +
                           ", " + formatNumber(*max_) + "]");
  }
}

KeySpec& KeySpec::range(double min, double max) {
  setBound(min_, min, "range()");
  setBound(max_, max, "range()");
  return *this;
}

KeySpec& KeySpec::atLeast(double min) {
  setBound(min_, min, "atLeast()");
  return *this;
}

KeySpec& KeySpec::atMost(double max) {
  setBound(max_, max, "atMost()");
  return *this;
}

KeySpec& KeySpec::length(std::size_t n) { return length(n, n); }

KeySpec& KeySpec::length(std::size_t min, std::size_t max) {
  requireType({ValueType::DoubleList}, "length()");
  if (min > max) {
    throw std::logic_error("config schema: " + path_ + ": length(" + std::to_string(min) + ", " +
                           std::to_string(max) + ") is an empty range");
  }
  min_length_ = min;
  max_length_ = max;
  return *this;
}

namespace {

void requireNoPresence(bool has_default, const std::string& path, std::string_view what) {
  if (has_default) {
    throw std::logic_error("config schema: " + path + ": " + std::string(what) +
                           " contradicts the default it already has");
  }
}

}  // namespace

KeySpec& KeySpec::defaults(bool value) {
  requireType({ValueType::Bool}, "a bool default");
  default_ = value;
  presence_ = Presence::Defaulted;
  return *this;
}

KeySpec& KeySpec::defaults(int value) { return defaults(static_cast<std::int64_t>(value)); }

KeySpec& KeySpec::defaults(std::int64_t value) {
  requireType({ValueType::Int, ValueType::Double}, "an integer default");
  if (type_ == ValueType::Double) {
    default_ = static_cast<double>(value);
  } else {
    default_ = value;
  }
  presence_ = Presence::Defaulted;
  return *this;
}

KeySpec& KeySpec::defaults(double value) {
  requireType({ValueType::Double}, "a floating-point default");
  default_ = value;
  presence_ = Presence::Defaulted;
  return *this;
}

KeySpec& KeySpec::defaults(const char* value) {
  if (value == nullptr) {
    throw std::logic_error("config schema: " + path_ + ": null string default");
  }
  return defaults(std::string(value));
}

KeySpec& KeySpec::defaults(std::string value) {
  requireType({ValueType::String, ValueType::Enum}, "a string default");
  default_ = std::move(value);
  presence_ = Presence::Defaulted;
  return *this;
}

KeySpec& KeySpec::defaults(std::vector<double> value) {
  requireType({ValueType::DoubleList}, "a list default");
  default_ = std::move(value);
  presence_ = Presence::Defaulted;
  return *this;
}

KeySpec& KeySpec::required() {
  requireNoPresence(default_.has_value(), path_, "required()");
  presence_ = Presence::Required;
  return *this;
}

KeySpec& KeySpec::optional() {
  requireNoPresence(default_.has_value(), path_, "optional()");
  presence_ = Presence::Optional;
  return *this;
}

namespace {

std::string rangeText(const std::optional<double>& min, const std::optional<double>& max) {
  if (min && max) return " in [" + formatNumber(*min) + ", " + formatNumber(*max) + "]";
  if (min) return " >= " + formatNumber(*min);
  if (max) return " <= " + formatNumber(*max);
  return "";
}

}  // namespace

std::string KeySpec::expectation() const {
  switch (type_) {
    case ValueType::Bool:
      return "true or false";
    case ValueType::Int:
      return "an integer" + rangeText(min_, max_);
    case ValueType::Double:
      return "a number" + rangeText(min_, max_);
    case ValueType::String:
      return "a string";
    case ValueType::Enum: {
      std::string out = "one of ";
      for (std::size_t i = 0; i < allowed_.size(); ++i) {
        if (i > 0) out += "|";
        out += allowed_[i];
      }
      return out;
    }
    case ValueType::DoubleList: {
      std::string count;
      const bool single = min_length_ && max_length_ && *min_length_ == 1 && *max_length_ == 1;
      if (min_length_ && max_length_ && *min_length_ == *max_length_) {
        count = std::to_string(*min_length_) + " ";
      } else if (min_length_ && max_length_ && *max_length_ != kUnlimited) {
        count = std::to_string(*min_length_) + " to " + std::to_string(*max_length_) + " ";
      } else if (min_length_) {
        count = "at least " + std::to_string(*min_length_) + " ";
      }
      return "a list of " + count + (single ? "number" : "numbers") + rangeText(min_, max_);
    }
  }
  return "a value";
}

std::string KeySpec::elementExpectation() const { return "a number" + rangeText(min_, max_); }

bool KeySpec::inRange(double v) const {
  // Int values are compared as doubles; the bounds are whole numbers, so only values beyond
  // 2^53 could round across a bound, far outside any configuration range.
  return (!min_ || v >= *min_) && (!max_ || v <= *max_);
}

bool KeySpec::acceptsLength(std::size_t n) const {
  return (!min_length_ || n >= *min_length_) && (!max_length_ || n <= *max_length_);
}

bool KeySpec::accepts(const ConfigValue& value) const {
  switch (type_) {
    case ValueType::Bool:
      return std::holds_alternative<bool>(value);
    case ValueType::Int:
      return std::holds_alternative<std::int64_t>(value) &&
             inRange(static_cast<double>(std::get<std::int64_t>(value)));
    case ValueType::Double:
      return std::holds_alternative<double>(value) && std::isfinite(std::get<double>(value)) &&
             inRange(std::get<double>(value));
    case ValueType::String:
      return std::holds_alternative<std::string>(value);
    case ValueType::Enum:
      return std::holds_alternative<std::string>(value) &&
             std::find(allowed_.begin(), allowed_.end(), std::get<std::string>(value)) !=
                 allowed_.end();
    case ValueType::DoubleList: {
      if (!std::holds_alternative<std::vector<double>>(value)) return false;
      const auto& list = std::get<std::vector<double>>(value);
      return acceptsLength(list.size()) && std::all_of(list.begin(), list.end(), [this](double v) {
               return std::isfinite(v) && inRange(v);
             });
    }
  }
  return false;
}

}  // namespace omni::frame

// Config: typed access to the validated values, sections, and the --print-config dump.

#include "frame/config.hpp"

#include <algorithm>
#include <limits>

#include "frame/config_text.hpp"
#include "frame/config_values.hpp"

namespace omni::frame {

namespace {

template <class T>
constexpr std::string_view typeName() {
  if constexpr (std::is_same_v<T, bool>) return "bool";
  if constexpr (std::is_same_v<T, int>) return "int";
  if constexpr (std::is_same_v<T, std::int64_t>) return "std::int64_t";
  if constexpr (std::is_same_v<T, double>) return "double";
  if constexpr (std::is_same_v<T, std::string>) return "std::string";
  if constexpr (std::is_same_v<T, std::vector<double>>) return "std::vector<double>";
}

template <class T>
bool readableAs(ValueType type) {
  if constexpr (std::is_same_v<T, bool>) return type == ValueType::Bool;
  if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
    return type == ValueType::Int;
  }
  if constexpr (std::is_same_v<T, double>) return type == ValueType::Double;
  if constexpr (std::is_same_v<T, std::string>) {
    return type == ValueType::String || type == ValueType::Enum;
  }
  if constexpr (std::is_same_v<T, std::vector<double>>) return type == ValueType::DoubleList;
}

template <class T>
void checkReadable(const KeySpec& spec) {
  if (!readableAs<T>(spec.type())) {
    throw std::logic_error("config: '" + spec.path() + "' is a " +
                           std::string(toString(spec.type())) + " key, not readable as " +
                           std::string(typeName<T>()));
  }
}

template <class T>
T convert(const KeySpec& spec, const ConfigValue& value) {
  if constexpr (std::is_same_v<T, int>) {
    const std::int64_t v = std::get<std::int64_t>(value);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      throw std::out_of_range(
          "config: '" + spec.path() + "' = " + std::to_string(v) +
          " does not fit an int; read it as std::int64_t or give the key a range");
    }
    return static_cast<int>(v);
  } else {
    return std::get<T>(value);
  }
}

}  // namespace

const Config::Entry& Config::entry(std::string_view path) const {
  const auto it = index_.find(path);
  if (it == index_.end()) {
    throw std::logic_error("config: '" + std::string(path) + "' is not a declared key");
  }
  return entries_[it->second];
}

template <ConfigType T>
T Config::get(std::string_view path) const {
  const Entry& e = entry(path);
  checkReadable<T>(e.spec);
  if (!e.value) {
    throw std::logic_error("config: optional key '" + e.spec.path() +
                           "' is not set; read it with find()");
  }
  return convert<T>(e.spec, *e.value);
}

template <ConfigType T>
std::optional<T> Config::find(std::string_view path) const {
  const Entry& e = entry(path);
  checkReadable<T>(e.spec);
  if (!e.value) return std::nullopt;
  return convert<T>(e.spec, *e.value);
}

template bool Config::get<bool>(std::string_view) const;
template int Config::get<int>(std::string_view) const;
template std::int64_t Config::get<std::int64_t>(std::string_view) const;
template double Config::get<double>(std::string_view) const;
template std::string Config::get<std::string>(std::string_view) const;
template std::vector<double> Config::get<std::vector<double>>(std::string_view) const;
template std::optional<bool> Config::find<bool>(std::string_view) const;
template std::optional<int> Config::find<int>(std::string_view) const;
template std::optional<std::int64_t> Config::find<std::int64_t>(std::string_view) const;
template std::optional<double> Config::find<double>(std::string_view) const;
template std::optional<std::string> Config::find<std::string>(std::string_view) const;
template std::optional<std::vector<double>> Config::find<std::vector<double>>(
    std::string_view) const;

bool Config::has(std::string_view path) const { return entry(path).value.has_value(); }

const std::string& Config::origin(std::string_view path) const { return entry(path).origin; }

const KeySpec& Config::spec(std::string_view path) const { return entry(path).spec; }

ConfigSection Config::section(std::string_view path) const {
  return ConfigSection(*this, std::string(path));
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.spec.path());
  return out;
}

namespace {

// Plain YAML where it reads back as the same string, double-quoted otherwise.
std::string yamlString(const std::string& s) {
  const bool plain_chars = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '/' || c == '-';
  });
  const bool null_like = s == "null" || s == "Null" || s == "NULL" || s == "~";
  if (plain_chars && !null_like && s.front() != '-' && s.front() != '.') return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += detail::oneLine(std::string_view(&c, 1));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string yamlValue(const ConfigValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return yamlString(*s);
  return detail::formatValue(value);
}

// The next path component of each key under `prefix`, in first-appearance order.
std::vector<std::string> childNames(const std::vector<std::string>& paths,
                                    const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::string_view rest = p;
    if (!prefix.empty()) {
      if (rest.size() <= prefix.size() || rest.substr(0, prefix.size()) != prefix ||
          rest[prefix.size()] != '.') {
        continue;
      }
      rest.remove_prefix(prefix.size() + 1);
    }
    const std::string name(rest.substr(0, rest.find('.')));
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

}  // namespace

std::string Config::toYaml() const {
  const std::vector<std::string> paths = keys();
  std::string out = "# Effective configuration (" + source_ +
                    "). After each value: where it came from - what it means.\n";
  const auto emit = [&](const auto& self, const std::string& prefix, std::size_t indent) -> void {
    const std::string pad(indent, ' ');
    for (const auto& name : childNames(paths, prefix)) {
      const std::string path = joinKey(prefix, name);
      const auto it = index_.find(path);
      if (it == index_.end()) {
        out += pad + name + ":\n";
        self(self, path, indent + 2);
        continue;
      }
      const Entry& e = entries_[it->second];
      if (e.value) {
        out += pad + name + ": " + yamlValue(*e.value) + "  # " + e.origin + " - " +
               e.spec.description() + "\n";
      } else {
        out += pad + "# " + name + ": (not set) - " + e.spec.description() + "\n";
      }
    }
  };
  emit(emit, "", 0);
  return out;
}

ConfigSection::ConfigSection(const Config& config, std::string path)
    : config_(&config), prefix_(std::move(path)) {}

bool ConfigSection::has(std::string_view key) const { return config_->has(path(key)); }

ConfigSection ConfigSection::section(std::string_view key) const {
  return ConfigSection(*config_, path(key));
}

std::string ConfigSection::path(std::string_view key) const { return joinKey(prefix_, key); }

}  // namespace omni::frame

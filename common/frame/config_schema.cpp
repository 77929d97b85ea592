// ConfigSchema: the declarations and the loader (YAML file, then overrides, then the check for
// required keys).

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>

#include "frame/config.hpp"
#include "frame/config_text.hpp"
#include "frame/config_values.hpp"

namespace omni::frame {

using detail::RawValue;

namespace {

bool startsWithSection(std::string_view path, std::string_view section) {
  return path.size() > section.size() && path.substr(0, section.size()) == section &&
         path[section.size()] == '.';
}

void checkPath(const std::string& path) {
  bool ok = !path.empty() && path.front() != '.' && path.back() != '.' &&
            path.find("..") == std::string::npos;
  for (const char c : path) {
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.');
  }
  if (!ok) {
    throw std::logic_error("config schema: '" + path +
                           "' is not a key path (lowercase letters, digits and '_', components "
                           "joined by '.')");
  }
}

void checkDescription(const std::string& path, const std::string& description) {
  if (description.empty() || description.find_first_of("\r\n") != std::string::npos) {
    throw std::logic_error("config schema: " + path +
                           ": the description must be one non-empty line");
  }
}

std::optional<int> lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return std::nullopt;
  return mark.line + 1;
}

RawValue toRaw(const YAML::Node& node) {
  RawValue raw;
  raw.line = lineOf(node);
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      raw.kind = RawValue::Kind::Scalar;
      raw.text = node.Scalar();
      break;
    case YAML::NodeType::Sequence:
      raw.kind = RawValue::Kind::List;
      for (const auto& item : node) raw.items.push_back(toRaw(item));
      break;
    case YAML::NodeType::Map:
      raw.kind = RawValue::Kind::Map;
      break;
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      raw.kind = RawValue::Kind::Null;
      break;
  }
  return raw;
}

std::string listNames(const std::vector<std::string>& names) {
  constexpr std::size_t kMaxListed = 12;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kMaxListed; ++i) {
    if (i > 0) out += ", ";
    out += names[i];
  }
  if (names.size() > kMaxListed) out += ", ...";
  return out;
}

std::string readFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw ConfigError(name, std::nullopt, "", "cannot read config file: it is a directory");
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(name.c_str(), "rb"),
                                                          &std::fclose);
  if (!f) {
    throw ConfigError(name, std::nullopt, "",
                      std::string("cannot open config file: ") + std::strerror(errno));
  }
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) text.append(buf, n);
  if (std::ferror(f.get())) {
    throw ConfigError(name, std::nullopt, "",
                      std::string("cannot read config file: ") + std::strerror(errno));
  }
  return text;
}

}  // namespace

// Builds one Config: defaults first, then the document, then the overrides.
struct ConfigSchema::Loader {
  const ConfigSchema& schema;
  std::string source;
  Config config;

  Loader(const ConfigSchema& s, std::string src) : schema(s), source(std::move(src)) {
    config.source_ = source;
    for (const KeySpec& spec : schema.keys_) {
      if (spec.default_ && !spec.accepts(*spec.default_)) {
        throw std::logic_error("config schema: " + spec.path() + ": the default " +
                               detail::formatValue(*spec.default_) + " is not " +
                               spec.expectation());
      }
      config.index_.emplace(spec.path(), config.entries_.size());
      config.entries_.push_back(Config::Entry{spec, spec.default_, spec.default_ ? "default" : ""});
    }
  }

  void set(const std::string& path, ConfigValue value, std::string origin) {
    Config::Entry& e = config.entries_[config.index_.at(path)];
    e.value = std::move(value);
    e.origin = std::move(origin);
  }

  [[noreturn]] void unknownKey(const std::string& where, std::optional<int> line,
                               const std::string& section, const std::string& name) const {
    const std::vector<std::string> siblings = schema.children(section);
    std::string problem = "unknown key '" + detail::oneLine(name) + "'";
    if (const auto suggestion = detail::closestName(name, siblings)) {
      problem += " (did you mean '" + *suggestion + "'?)";
    } else if (!siblings.empty()) {
      problem += " (allowed here: " + listNames(siblings) + ")";
    } else {
      problem += " (this program reads no configuration keys)";
    }
    throw ConfigError(where, line, joinKey(section, name), problem);
  }

  void readDocument(std::string_view text) {
    std::vector<YAML::Node> documents;
    try {
      documents = YAML::LoadAll(std::string(text));
    } catch (const YAML::ParserException& e) {
      const std::optional<int> line =
          e.mark.is_null() ? std::nullopt : std::optional<int>(e.mark.line + 1);
      std::string problem = "malformed YAML: " + e.msg;
      if (!e.mark.is_null()) problem += " (column " + std::to_string(e.mark.column + 1) + ")";
      throw ConfigError(source, line, "", problem);
    } catch (const YAML::Exception& e) {
      throw ConfigError(source, std::nullopt, "", "malformed YAML: " + e.msg);
    }
    if (documents.empty()) return;
    if (documents.size() > 1) {
      throw ConfigError(source, lineOf(documents[1]), "",
                        "expected one YAML document, found " + std::to_string(documents.size()));
    }
    const YAML::Node& root = documents.front();
    if (root.IsNull()) return;
    if (!root.IsMap()) {
      throw ConfigError(
          source, lineOf(root), "",
          "expected a map of keys at the top level, got " + detail::describeRaw(toRaw(root)));
    }
    walkMap(root, "");
  }

  void walkMap(const YAML::Node& map, const std::string& prefix) {
    std::map<std::string, std::optional<int>> seen;
    // By value: yaml-cpp's iterator hands out a temporary proxy, so `it->first` would dangle.
    for (const auto& entry : map) {
      const YAML::Node key = entry.first;
      const YAML::Node value = entry.second;
      const std::optional<int> line = lineOf(key);
      if (!key.IsScalar()) {
        throw ConfigError(source, line, prefix,
                          "keys must be plain names, got " + detail::describeRaw(toRaw(key)));
      }
      const std::string& name = key.Scalar();
      const std::string path = joinKey(prefix, name);
      if (const auto [first, inserted] = seen.emplace(name, line); !inserted) {
        throw ConfigError(
            source, line, path,
            "duplicate key" + (first->second
                                   ? " (first given on line " + std::to_string(*first->second) + ")"
                                   : std::string()));
      }
      if (schema.isSkipped(path)) continue;
      if (const KeySpec* spec = schema.find(path)) {
        // Report at the key's line: a null value has no position of its own, and for a block
        // list the key is where the reader looks.
        ConfigValue v = detail::validateValue(*spec, toRaw(value), {source, line, path});
        set(path, std::move(v), line ? source + ":" + std::to_string(*line) : source);
      } else if (schema.isSection(path)) {
        if (value.IsMap()) {
          walkMap(value, path);
        } else if (!value.IsNull()) {  // an empty section leaves its defaults
          throw ConfigError(source, line, path,
                            "expected a section of keys, got " + detail::describeRaw(toRaw(value)));
        }
      } else {
        unknownKey(source, line, prefix, name);
      }
    }
  }

  static RawValue overrideValue(const KeySpec& spec, const std::string& text) {
    RawValue raw;
    raw.kind = RawValue::Kind::Scalar;
    raw.text = text;
    if (spec.type() != ValueType::DoubleList) return raw;
    // A list comes as YAML flow text, "[1, 2.5]"; anything that is not one is reported as the
    // scalar it is.
    try {
      const YAML::Node node = YAML::Load(text);
      if (node.IsSequence()) {
        raw = toRaw(node);
        raw.line.reset();
        for (auto& item : raw.items) item.line.reset();
      }
    } catch (const YAML::Exception&) {
    }
    return raw;
  }

  void applyOverride(const ConfigOverride& o) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = o.key.find('.', start);
      parts.push_back(o.key.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    std::string section;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts[i].empty()) {
        throw ConfigError(o.source, std::nullopt, o.key,
                          "malformed key (an empty name between dots)");
      }
      const std::string path = joinKey(section, parts[i]);
      if (schema.isSkipped(path)) return;  // another program's key; see skipSection
      if (const KeySpec* spec = schema.find(path)) {
        if (i + 1 < parts.size()) {
          throw ConfigError(o.source, std::nullopt, joinKey(path, parts[i + 1]),
                            "unknown key '" + detail::oneLine(parts[i + 1]) + "' ('" + path +
                                "' is a value, not a section)");
        }
        set(path, detail::validateValue(*spec, overrideValue(*spec, o.value), {o.source, {}, path}),
            o.source);
        return;
      }
      if (!schema.isSection(path)) unknownKey(o.source, std::nullopt, section, parts[i]);
      if (i + 1 == parts.size()) {
        throw ConfigError(o.source, std::nullopt, path,
                          "is a section, not a value (set one of its keys, e.g. '" +
                              joinKey(path, schema.children(path).front()) + "')");
      }
      section = path;
    }
  }

  void checkRequired() const {
    for (const auto& e : config.entries_) {
      if (e.spec.isRequired() && !e.value) {
        throw ConfigError(source, std::nullopt, e.spec.path(),
                          "missing required key: " + e.spec.description() + " (expected " +
                              e.spec.expectation() + ")");
      }
    }
  }

  Config finish(const std::vector<ConfigOverride>& overrides) {
    for (const auto& o : overrides) applyOverride(o);
    checkRequired();
    return std::move(config);
  }
};

KeySpec& ConfigSchema::add(std::string path, ValueType type, std::string description) {
  checkPath(path);
  checkDescription(path, description);
  for (const KeySpec& k : keys_) {
    if (k.path() == path) throw std::logic_error("config schema: '" + path + "' is declared twice");
    if (startsWithSection(k.path(), path)) {
      throw std::logic_error("config schema: '" + path + "' is already a section (of '" + k.path() +
                             "')");
    }
    if (startsWithSection(path, k.path())) {
      throw std::logic_error("config schema: '" + path + "' lies inside the key '" + k.path() +
                             "'");
    }
  }
  for (const auto& s : skipped_) {
    if (path == s || startsWithSection(path, s) || startsWithSection(s, path)) {
      throw std::logic_error("config schema: '" + path + "' overlaps the skipped section '" + s +
                             "'");
    }
  }
  keys_.push_back(KeySpec(std::move(path), type, std::move(description)));
  return keys_.back();
}

KeySpec& ConfigSchema::flag(std::string path, std::string description) {
  return add(std::move(path), ValueType::Bool, std::move(description));
}

KeySpec& ConfigSchema::integer(std::string path, std::string description) {
  return add(std::move(path), ValueType::Int, std::move(description));
}

KeySpec& ConfigSchema::number(std::string path, std::string description) {
  return add(std::move(path), ValueType::Double, std::move(description));
}

KeySpec& ConfigSchema::text(std::string path, std::string description) {
  return add(std::move(path), ValueType::String, std::move(description));
}

KeySpec& ConfigSchema::choice(std::string path, std::vector<std::string> allowed,
                              std::string description) {
  if (allowed.empty()) {
    throw std::logic_error("config schema: " + path + ": a choice needs at least one value");
  }
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (allowed[i].empty() || allowed[i].find_first_of("|\r\n") != std::string::npos ||
        std::find(allowed.begin(), allowed.begin() + static_cast<std::ptrdiff_t>(i), allowed[i]) !=
            allowed.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::logic_error("config schema: " + path + ": the choice '" + allowed[i] +
                             "' is empty, repeated or contains '|' or a line break");
    }
  }
  KeySpec& spec = add(std::move(path), ValueType::Enum, std::move(description));
  spec.allowed_ = std::move(allowed);
  return spec;
}

KeySpec& ConfigSchema::numbers(std::string path, std::string description) {
  return add(std::move(path), ValueType::DoubleList, std::move(description));
}

void ConfigSchema::skipSection(std::string path) {
  checkPath(path);
  if (std::find(skipped_.begin(), skipped_.end(), path) != skipped_.end()) return;
  for (const KeySpec& k : keys_) {
    if (k.path() == path || startsWithSection(k.path(), path) ||
        startsWithSection(path, k.path())) {
      throw std::logic_error("config schema: cannot skip '" + path + "': it overlaps the key '" +
                             k.path() + "'");
    }
  }
  skipped_.push_back(std::move(path));
}

const KeySpec* ConfigSchema::find(std::string_view path) const {
  for (const KeySpec& k : keys_) {
    if (k.path() == path) return &k;
  }
  return nullptr;
}

bool ConfigSchema::isSkipped(std::string_view path) const {
  return std::any_of(skipped_.begin(), skipped_.end(),
                     [&](const std::string& s) { return path == s || startsWithSection(path, s); });
}

bool ConfigSchema::isSection(std::string_view path) const {
  return std::any_of(keys_.begin(), keys_.end(),
                     [&](const KeySpec& k) { return startsWithSection(k.path(), path); }) ||
         std::any_of(skipped_.begin(), skipped_.end(),
                     [&](const std::string& s) { return startsWithSection(s, path); });
}

bool ConfigSchema::declares(std::string_view path) const {
  return find(path) != nullptr || isSection(path) || isSkipped(path);
}

std::vector<std::string> ConfigSchema::children(std::string_view section) const {
  std::vector<std::string> out;
  const auto addChild = [&](std::string_view p) {
    if (!section.empty()) {
      if (!startsWithSection(p, section)) return;
      p.remove_prefix(section.size() + 1);
    }
    std::string name(p.substr(0, p.find('.')));
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(std::move(name));
  };
  for (const KeySpec& k : keys_) addChild(k.path());
  for (const auto& s : skipped_) addChild(s);
  return out;
}

Config ConfigSchema::load(const std::filesystem::path& file,
                          const std::vector<ConfigOverride>& overrides) const {
  Loader loader(*this, file.string());
  loader.readDocument(readFile(file));
  return loader.finish(overrides);
}

Config ConfigSchema::parse(std::string_view yaml, std::string source,
                           const std::vector<ConfigOverride>& overrides) const {
  Loader loader(*this, std::move(source));
  loader.readDocument(yaml);
  return loader.finish(overrides);
}

Config ConfigSchema::defaults(const std::vector<ConfigOverride>& overrides) const {
  Loader loader(*this, "(no config file)");
  return loader.finish(overrides);
}

}  // namespace omni::frame

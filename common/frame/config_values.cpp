#include "frame/config_values.hpp"

#include <algorithm>
#include <cstdint>

#include "frame/config_text.hpp"

namespace omni::frame::detail {

std::string describeRaw(const RawValue& raw) {
  switch (raw.kind) {
    case RawValue::Kind::Null:
      return "nothing";
    case RawValue::Kind::Scalar:
      return describeScalar(raw.text);
    case RawValue::Kind::List:
      return "a list";
    case RawValue::Kind::Map:
      return "a section";
  }
  return "nothing";
}

namespace {

[[noreturn]] void fail(const ValueSite& site, const std::string& key, std::optional<int> line,
                       const std::string& expected, const std::string& got) {
  throw ConfigError(site.source, line, key, "expected " + expected + ", got " + got);
}

[[noreturn]] void fail(const ValueSite& site, const KeySpec& spec, const std::string& got) {
  fail(site, site.key, site.line, spec.expectation(), got);
}

}  // namespace

ConfigValue validateValue(const KeySpec& spec, const RawValue& raw, const ValueSite& site) {
  if (spec.type() == ValueType::DoubleList) {
    if (raw.kind != RawValue::Kind::List) fail(site, spec, describeRaw(raw));
    if (!spec.acceptsLength(raw.items.size())) {
      fail(site, spec, "a list of " + std::to_string(raw.items.size()));
    }
    std::vector<double> values;
    values.reserve(raw.items.size());
    for (std::size_t i = 0; i < raw.items.size(); ++i) {
      const RawValue& item = raw.items[i];
      const auto v = item.kind == RawValue::Kind::Scalar ? parseDouble(item.text) : std::nullopt;
      if (!v || !spec.inRange(*v)) {
        fail(site, site.key + "[" + std::to_string(i) + "]", item.line ? item.line : site.line,
             spec.elementExpectation(), describeRaw(item));
      }
      values.push_back(*v);
    }
    return values;
  }
  if (raw.kind != RawValue::Kind::Scalar) fail(site, spec, describeRaw(raw));
  const std::string& text = raw.text;
  switch (spec.type()) {
    case ValueType::Bool: {
      const auto v = parseBool(text);
      if (!v) fail(site, spec, describeScalar(text));
      return *v;
    }
    case ValueType::Int: {
      const auto v = parseInteger(text);
      if (!v || !spec.inRange(static_cast<double>(*v))) fail(site, spec, describeScalar(text));
      return static_cast<std::int64_t>(*v);
    }
    case ValueType::Double: {
      const auto v = parseDouble(text);
      if (!v || !spec.inRange(*v)) fail(site, spec, describeScalar(text));
      return *v;
    }
    case ValueType::String:
      return text;
    case ValueType::Enum:
      if (std::find(spec.allowed().begin(), spec.allowed().end(), text) == spec.allowed().end()) {
        fail(site, spec, describeScalar(text));
      }
      return text;
    case ValueType::DoubleList:
      break;
  }
  fail(site, spec, describeRaw(raw));
}

std::string formatValue(const ConfigValue& value) {
  struct Visitor {
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(double v) const { return formatNumber(v); }
    std::string operator()(const std::string& v) const { return v; }
    std::string operator()(const std::vector<double>& v) const {
      std::string out = "[";
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += ", ";
        out += formatNumber(v[i]);
      }
      return out + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

}  // namespace omni::frame::detail

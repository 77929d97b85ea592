#include "referee_bridge/command_parser.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

namespace omni::referee_bridge {
namespace {

using nlohmann::json;

ParseFailure failure(ParseError error, std::string detail) {
  return ParseFailure{error, std::move(detail)};
}

// Maximum nesting of [ and { outside strings; stops counting once past the limit.
int nestingDepth(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > deepest) deepest = depth;
      if (deepest > kMaxDepth) return deepest;
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return deepest;
}

// robotID: absent/null → 0; an integer or a string of digits → its value; else nullopt.
std::optional<long long> robotId(const json& object) {
  const auto it = object.find("robotID");
  if (it == object.end() || it->is_null()) return 0;
  if (it->is_number_integer()) return it->get<long long>();
  if (it->is_number_float()) {
    const double v = it->get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e6) {
      return static_cast<long long>(v);
    }
    return std::nullopt;
  }
  if (it->is_string()) {
    const std::string& s = it->get_ref<const std::string&>();
    if (s.empty() || s.size() > 6) return std::nullopt;
    long long v = 0;
    for (const char c : s) {
      if (c < '0' || c > '9') return std::nullopt;
      v = v * 10 + (c - '0');
    }
    return v;
  }
  return std::nullopt;
}

}  // namespace

std::string_view toString(ParseError error) {
  switch (error) {
    case ParseError::Junk:
      return "junk";
    case ParseError::Malformed:
      return "malformed";
    case ParseError::Unknown:
      return "unknown";
  }
  return "?";
}

bool isJsonText(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
      if (c == 0x7f) return false;
      ++i;
      continue;
    }
    std::size_t extra = 0;
    unsigned char min_second = 0x80, max_second = 0xbf;
    if (c >= 0xc2 && c <= 0xdf) {
      extra = 1;
    } else if (c >= 0xe0 && c <= 0xef) {
      extra = 2;
      if (c == 0xe0) min_second = 0xa0;  // no overlong forms
      if (c == 0xed) max_second = 0x9f;  // no surrogates
    } else if (c >= 0xf0 && c <= 0xf4) {
      extra = 3;
      if (c == 0xf0) min_second = 0x90;
      if (c == 0xf4) max_second = 0x8f;
    } else {
      return false;
    }
    if (i + extra >= text.size()) return false;  // truncated sequence
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      const unsigned char lo = k == 1 ? min_second : 0x80;
      const unsigned char hi = k == 1 ? max_second : 0xbf;
      if (b < lo || b > hi) return false;
    }
    i += extra + 1;
  }
  return true;
}

std::string printable(std::string_view text, std::size_t max) {
  std::string out;
  for (const char ch : text.substr(0, max)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(ch);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (text.size() > max) out += "...";
  return out;
}

ParseResult parseJsonCommand(std::string_view frame) {
  if (!isJsonText(frame)) return failure(ParseError::Junk, "not JSON text: " + printable(frame));
  if (nestingDepth(frame) > kMaxDepth) {
    return failure(ParseError::Malformed, "JSON nested too deeply");
  }
  const json doc = json::parse(frame.begin(), frame.end(), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded())
    return failure(ParseError::Malformed, "invalid JSON: " + printable(frame));
  if (!doc.is_object()) return failure(ParseError::Malformed, "not a JSON object");

  const auto command = doc.find("command");
  if (command == doc.end() || !command->is_string()) {
    return failure(ParseError::Malformed, "no \"command\" string");
  }
  const std::string& name = command->get_ref<const std::string&>();
  if (name.empty()) return Ignored{};

  std::string target;
  if (const auto t = doc.find("targetTeam"); t != doc.end() && !t->is_null()) {
    if (!t->is_string()) return failure(ParseError::Malformed, "\"targetTeam\" is not a string");
    target = t->get<std::string>();
  }
  const std::optional<long long> robot = robotId(doc);

  const std::optional<Command> known = commandFromName(name);
  if (!known) return failure(ParseError::Unknown, "unknown command '" + printable(name, 40) + "'");

  RefboxMessage message;
  message.command = *known;
  if (namesRobot(*known)) {
    if (!robot || *robot < 0 || *robot > kMaxRobotId) {
      return failure(ParseError::Malformed, std::string(commandName(*known)) + ": bad robotID");
    }
    if (requiresRobot(*known) && *robot == 0) {
      return failure(ParseError::Malformed, std::string(commandName(*known)) + " without robotID");
    }
    message.robot_id = static_cast<int>(*robot);
  }
  if (isTeamCommand(*known)) {
    if (target.empty()) {
      return failure(ParseError::Malformed,
                     std::string(commandName(*known)) + " without targetTeam");
    }
    message.target_team = std::move(target);
  }
  return message;
}

}  // namespace omni::referee_bridge

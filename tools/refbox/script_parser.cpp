#include "script_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "refbox_commands.hpp"

namespace omni::refbox {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) {
    s.remove_prefix(1);
  }
  while (!s.empty() && isSpace(s.back())) {
    s.remove_suffix(1);
  }
  return s;
}

// The first whitespace-separated token of `s`, removed from it.
std::string_view nextToken(std::string_view& s) {
  s = trim(s);
  std::size_t end = 0;
  while (end < s.size() && !isSpace(s[end])) {
    ++end;
  }
  const std::string_view token = s.substr(0, end);
  s.remove_prefix(end);
  return token;
}

std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

std::optional<int> parseRobot(std::string_view token) {
  if (token.empty() || token.size() > 2) {
    return std::nullopt;
  }
  int value = 0;
  for (const char c : token) {
    if (c < '0' || c > '9') {
      return std::nullopt;
    }
    value = value * 10 + (c - '0');
  }
  if (value < kMinRobotId || value > kMaxRobotId) {
    return std::nullopt;
  }
  return value;
}

bool allDigits(std::string_view token) {
  return !token.empty() &&
         std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Strips a "#" comment: at the start of the line, or after whitespace.
std::string_view stripComment(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '#' && (i == 0 || isSpace(s[i - 1]))) {
      return s.substr(0, i);
    }
  }
  return s;
}

// The command part of a line (after the time, if any).
ParsedLine parseAction(std::string_view rest, bool interactive) {
  ParsedLine out;
  std::string_view body = trim(rest);
  if (body.empty() || body.front() == '#') {
    return out;
  }
  std::string_view cursor = body;
  const std::string keyword = upper(nextToken(cursor));
  if (keyword == "RAW") {
    const std::string_view text = trim(cursor);
    if (text.empty()) {
      throw ParseError("RAW needs the text to send");
    }
    out.kind = ParsedLine::Kind::Raw;
    out.raw = std::string(text);
    return out;
  }
  cursor = stripComment(cursor);
  if (interactive && (keyword == "HELP" || keyword == "?")) {
    out.kind = ParsedLine::Kind::Help;
    return out;
  }
  if (interactive && keyword == "STATUS") {
    out.kind = ParsedLine::Kind::Status;
    return out;
  }
  if (interactive && (keyword == "QUIT" || keyword == "EXIT")) {
    out.kind = ParsedLine::Kind::Quit;
    return out;
  }
  const std::string name = keyword == "EMPTY" ? std::string() : keyword;
  const std::optional<CommandInfo> info = keyword == "" ? std::nullopt : findCommand(name);
  if (!info) {
    throw ParseError("unknown command \"" + keyword + "\" (type help for the list)");
  }
  if (info->name == kWelcome) {
    throw ParseError("WELCOME is sent by the box itself when it accepts a connection");
  }
  CommandRequest request;
  request.command = name;
  std::vector<std::string_view> args;
  for (std::string_view token = nextToken(cursor); !token.empty(); token = nextToken(cursor)) {
    args.push_back(token);
  }
  std::size_t next = 0;
  if (info->team) {
    if (args.empty() || allDigits(args[0])) {
      throw ParseError(keyword + " needs a target team: A, B or a team id");
    }
    const std::string target = upper(args[0]);
    if (target == "A" || target == "B") {
      request.target = TargetRef::onSide(target == "A" ? 0 : 1);
    } else {
      request.target = TargetRef::literal(std::string(args[0]));
    }
    next = 1;
  }
  for (; next < args.size(); ++next) {
    const std::optional<int> robot = parseRobot(args[next]);
    if (!robot) {
      throw ParseError("\"" + std::string(args[next]) + "\" is not a robot id 1..99" +
                       (info->team ? "" : " (" + keyword + " takes no target)"));
    }
    request.robots.push_back(*robot);
  }
  if (info->robot == RobotId::None && !request.robots.empty()) {
    throw ParseError(keyword + " carries no robot id");
  }
  if (info->robot == RobotId::Required && request.robots.empty()) {
    throw ParseError(keyword + " needs at least one robot id 1..99");
  }
  out.kind = ParsedLine::Kind::Command;
  out.request = std::move(request);
  return out;
}

}  // namespace

ParsedLine parseCommandLine(std::string_view line) { return parseAction(line, true); }

std::vector<ScriptEntry> parseScript(std::string_view text) {
  std::vector<ScriptEntry> entries;
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    ++number;
    const std::size_t newline = text.find('\n', pos);
    const std::size_t stop = newline == std::string_view::npos ? text.size() : newline;
    std::string_view cursor = trim(text.substr(pos, stop - pos));
    pos = stop + 1;
    if (cursor.empty() || cursor.front() == '#') {
      continue;
    }
    const std::string prefix = "line " + std::to_string(number) + ": ";
    const std::string time_text(nextToken(cursor));
    char* end = nullptr;
    const double time_s = std::strtod(time_text.c_str(), &end);
    if (end == time_text.c_str() || *end != '\0' || !std::isfinite(time_s) || time_s < 0.0) {
      throw ParseError(prefix + "expected a time in seconds >= 0, got \"" + time_text + "\"");
    }
    ParsedLine action;
    try {
      action = parseAction(cursor, false);
    } catch (const ParseError& e) {
      throw ParseError(prefix + e.what());
    }
    if (action.kind == ParsedLine::Kind::Empty) {
      throw ParseError(prefix + "a time without a command");
    }
    entries.push_back({time_s, number, std::move(action)});
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const ScriptEntry& a, const ScriptEntry& b) { return a.time_s < b.time_s; });
  return entries;
}

std::string commandHelp() {
  std::string text =
      "One command per line: COMMAND [TARGET] [ROBOT ...]\n"
      "  TARGET  A or B (first / second accepted connection) or a team id, e.g. 224.16.32.127:1\n"
      "  ROBOT   robotIDs 1..99 (SUBSTITUTION, IS_ALIVE: required, several make a burst;\n"
      "          REPAIR, REPAIR_END, cards: optional, one message per robot)\n"
      "  RAW <text>  sends the text as is with a NUL\n"
      "  status  connections and counters;  help  this text;  quit  stop the box\n"
      "Cards and REPAIR are held back until the next game-state change (a command marked *).\n"
      "Commands for both teams:";
  for (const CommandInfo& info : commandTable()) {
    if (!info.team) {
      text += " " + std::string(info.name) + (info.state_change ? "*" : "");
    }
  }
  text += "\nCommands for a team:";
  for (const CommandInfo& info : commandTable()) {
    if (info.team && info.name != kWelcome) {
      text += " " + (info.name.empty() ? std::string("EMPTY") : std::string(info.name));
    }
  }
  text += "\n";
  return text;
}

}  // namespace omni::refbox

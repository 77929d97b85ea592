#include "team_table.hpp"

#include <unistd.h>

#include <array>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace omni::refbox {
namespace {

std::string stringField(const nlohmann::json& row, const char* key, std::size_t index,
                        bool required) {
  const auto it = row.find(key);
  if (it == row.end() || !it->is_string()) {
    if (required) {
      throw std::invalid_argument("team table row " + std::to_string(index) + ": \"" + key +
                                  "\" is missing or not a string");
    }
    return {};
  }
  return it->get<std::string>();
}

bool isOctet(std::string_view text) {
  if (text.empty() || text.size() > 3) {
    return false;
  }
  int value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') {
      return false;
    }
    value = value * 10 + (c - '0');
  }
  return value <= 255;
}

std::filesystem::path executableDirectory() {
  std::array<char, 4096> buffer{};
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) {
    return {};
  }
  return std::filesystem::path(std::string(buffer.data(), static_cast<std::size_t>(n)))
      .parent_path();
}

bool isFile(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

}  // namespace

TeamTable TeamTable::fromJson(std::string_view text) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_array()) {
    throw std::invalid_argument("team table: not a JSON array");
  }
  TeamTable table;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const nlohmann::json& row = doc[i];
    if (!row.is_object()) {
      throw std::invalid_argument("team table row " + std::to_string(i) + ": not an object");
    }
    TeamEntry entry;
    entry.unicast = stringField(row, "UnicastAddr", i, true);
    entry.multicast = stringField(row, "MulticastAddr", i, true);
    entry.team = stringField(row, "Team", i, false);
    entry.short_name = stringField(row, "shortname8", i, false);
    entry.long_name = stringField(row, "longame24", i, false);  // sic: the real file's key
    table.rows_.push_back(std::move(entry));
  }
  return table;
}

TeamTable TeamTable::load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read the team table " + path.string());
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return fromJson(text.str());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

std::optional<TeamEntry> TeamTable::lookup(std::string_view address) const {
  const std::string pattern = subnetPattern(address);
  if (pattern.empty()) {
    return std::nullopt;
  }
  for (const TeamEntry& row : rows_) {
    if (row.unicast == pattern) {
      return row;
    }
  }
  return std::nullopt;
}

std::string subnetPattern(std::string_view address) {
  if (address == "::1" || address == "0:0:0:0:0:0:0:1") {
    return "127.0.0.*";
  }
  constexpr std::string_view kMapped = "::ffff:";
  if (address.substr(0, kMapped.size()) == kMapped) {
    address.remove_prefix(kMapped.size());
  }
  std::vector<std::string_view> octets;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = address.find('.', start);
    const std::string_view part =
        address.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    if (!isOctet(part) || octets.size() == 4) {
      return {};
    }
    octets.push_back(part);
    if (dot == std::string_view::npos) {
      break;
    }
    start = dot + 1;
  }
  if (octets.size() != 4) {
    return {};
  }
  return std::string(octets[0]) + "." + std::string(octets[1]) + "." + std::string(octets[2]) +
         ".*";
}

std::filesystem::path resolveTeamsFile(const std::filesystem::path& explicit_path) {
  if (!explicit_path.empty()) {
    return explicit_path;
  }
  if (const std::filesystem::path exe_dir = executableDirectory(); !exe_dir.empty()) {
    const std::filesystem::path installed =
        exe_dir.parent_path() / "share" / "omniteam" / "refbox" / "msl_teams.json";
    if (isFile(installed)) {
      return installed;
    }
    if (isFile(exe_dir / "msl_teams.json")) {
      return exe_dir / "msl_teams.json";
    }
  }
  return OMNI_REFBOX_SOURCE_TEAMS;
}

}  // namespace omni::refbox

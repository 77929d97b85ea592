#pragma once
// The RefBox team table (msl_teams.json): a client's source subnet "172.16.N.*" names a team and
// its multicast id "224.16.32.N". As in the real box (Comms.pde setteamfromip), the first three
// octets of the client's IPv4 address are matched against "UnicastAddr"; the IPv6 loopback counts
// as 127.0.0.*, which the table maps to LOCALHOST 224.16.32.127.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace omni::refbox {

/// One row of the table.
struct TeamEntry {
  std::string unicast;     ///< "172.16.37.*"
  std::string multicast;   ///< "224.16.32.37": the team's id on the wire (targetTeam)
  std::string team;        ///< "Attempto Tubingen"
  std::string short_name;  ///< "Attempto" (at most 8 characters)
  std::string long_name;   ///< at most 24 characters
};

class TeamTable {
 public:
  /// Parses the JSON array of the real box's file; throws std::invalid_argument naming the
  /// first bad row (not an object, a missing or non-string UnicastAddr / MulticastAddr).
  static TeamTable fromJson(std::string_view text);
  /// Reads and parses a file; throws std::runtime_error when it cannot be read.
  static TeamTable load(const std::filesystem::path& path);

  /// The team of a client address ("172.16.37.12", "127.0.0.1", "::1",
  /// "::ffff:127.0.0.1"), or nothing when no row matches.
  std::optional<TeamEntry> lookup(std::string_view address) const;

  std::size_t size() const { return rows_.size(); }

 private:
  std::vector<TeamEntry> rows_;
};

/// "172.16.37.*" for "172.16.37.12"; "127.0.0.*" for the IPv6 loopback; "" for anything that
/// is not an IPv4 (or IPv4-mapped) address.
std::string subnetPattern(std::string_view address);

/// The file to read: `explicit_path` when not empty; else
/// <executable dir>/../share/omniteam/refbox/msl_teams.json when it exists (installed); else
/// msl_teams.json next to the executable when it exists (the build copies it there); else the
/// source tree's tools/refbox/msl_teams.json.
std::filesystem::path resolveTeamsFile(const std::filesystem::path& explicit_path = {});

}  // namespace omni::refbox

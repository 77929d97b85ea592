#pragma once
// The DDS domains of DESIGN §3 and their numeric ids.
//
// A robot domain per robot (loopback and shared memory only), a team domain per team (the WLAN),
// and one field domain (simulation only). The ids come from (team, robot) and an offset, so that
// one host can run both teams of a simulated match and, next to it, test runs that never see
// each other's traffic:
//
//   field domain           offset + 0
//   team domain  (t)       offset + 1 + t                                   t = 0, 1
//   robot domain (t, r)    offset + 3 + t * kMaxRobotsPerTeam + (r - 1)     r = 1 .. 8
//
// One offset thus spans kDomainsPerOffset = 19 consecutive ids (offset .. offset + 18). With the
// default port mapping of the RTPS standard (port base 7400, domain gain 250) the highest usable
// domain id is 232, so the offset is limited to 0 .. 214. Deployment uses offset 0; concurrent
// test runs use multiples of 19 (see tests/integration), each a disjoint block of ids.
// The offset comes from a parameter or from the environment variable OMNI_DOMAIN_OFFSET, which
// is how a test hands its block of ids to the processes it starts.

#include <cstdint>
#include <string>
#include <string_view>

namespace omni::dds {

/// What a domain is for; it selects the participant profile and the topics allowed on it.
enum class DomainKind : std::uint8_t { Robot, Team, Field };

/// A DDS domain of the stack: its purpose and its numeric DDS domain id.
struct Domain {
  DomainKind kind = DomainKind::Robot;
  int id = 0;
};

inline constexpr int kTeamCount = 2;
inline constexpr int kMaxRobotsPerTeam = 8;
inline constexpr int kDomainsPerOffset = 1 + kTeamCount + kTeamCount * kMaxRobotsPerTeam;
/// Highest domain id whose ports stay below 65536 with the default RTPS port mapping.
inline constexpr int kMaxDomainId = 232;
inline constexpr int kMaxDomainOffset = kMaxDomainId - (kDomainsPerOffset - 1);
/// The environment variable that carries the domain offset to a process.
inline constexpr const char* kDomainOffsetEnv = "OMNI_DOMAIN_OFFSET";

/// Parses a domain offset ("0" .. "214", decimal, nothing else); throws std::invalid_argument.
int parseDomainOffset(std::string_view text);

/// The offset from OMNI_DOMAIN_OFFSET, or 0 when it is unset or empty; throws
/// std::invalid_argument when it is set to anything but a valid offset.
int domainOffsetFromEnvironment();

/// The field domain (simulation only). Throws std::invalid_argument for a bad offset.
Domain fieldDomain(int offset);
/// The domain of team `team` (0 or 1). Throws std::invalid_argument for a bad team or offset.
Domain teamDomain(int team, int offset);
/// The domain of robot `robot` (1 .. kMaxRobotsPerTeam) of team `team` (0 or 1).
/// Throws std::invalid_argument for a bad team, robot or offset.
Domain robotDomain(int team, int robot, int offset);

/// The same three with the offset taken from OMNI_DOMAIN_OFFSET.
Domain fieldDomain();
Domain teamDomain(int team);
Domain robotDomain(int team, int robot);

/// "robot", "team" or "field".
std::string_view toString(DomainKind kind);
/// E.g. "robot domain 7"; for log lines and error messages.
std::string describe(const Domain& domain);

}  // namespace omni::dds

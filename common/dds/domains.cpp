#include "dds/domains.hpp"

#include <charconv>
#include <cstdlib>
#include <stdexcept>

namespace omni::dds {
namespace {

void checkOffset(int offset) {
  if (offset < 0 || offset > kMaxDomainOffset) {
    throw std::invalid_argument("domain offset must be in [0, " + std::to_string(kMaxDomainOffset) +
                                "], got " + std::to_string(offset));
  }
}

void checkTeam(int team) {
  if (team < 0 || team >= kTeamCount) {
    throw std::invalid_argument("team must be 0 or 1, got " + std::to_string(team));
  }
}

void checkRobot(int robot) {
  if (robot < 1 || robot > kMaxRobotsPerTeam) {
    throw std::invalid_argument("robot must be in [1, " + std::to_string(kMaxRobotsPerTeam) +
                                "], got " + std::to_string(robot));
  }
}

}  // namespace

int parseDomainOffset(std::string_view text) {
  int value = 0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc{} || ptr != end) {
    throw std::invalid_argument(
        std::string(kDomainOffsetEnv) + " must be a decimal integer in [0, " +
        std::to_string(kMaxDomainOffset) + "], got \"" + std::string(text) + "\"");
  }
  checkOffset(value);
  return value;
}

int domainOffsetFromEnvironment() {
  const char* const text = std::getenv(kDomainOffsetEnv);
  if (text == nullptr || *text == '\0') {
    return 0;
  }
  return parseDomainOffset(text);
}

Domain fieldDomain(int offset) {
  checkOffset(offset);
  return {DomainKind::Field, offset};
}

Domain teamDomain(int team, int offset) {
  checkTeam(team);
  checkOffset(offset);
  return {DomainKind::Team, offset + 1 + team};
}

Domain robotDomain(int team, int robot, int offset) {
  checkTeam(team);
  checkRobot(robot);
  checkOffset(offset);
  return {DomainKind::Robot, offset + 1 + kTeamCount + team * kMaxRobotsPerTeam + (robot - 1)};
}

Domain fieldDomain() { return fieldDomain(domainOffsetFromEnvironment()); }
Domain teamDomain(int team) { return teamDomain(team, domainOffsetFromEnvironment()); }
Domain robotDomain(int team, int robot) {
  return robotDomain(team, robot, domainOffsetFromEnvironment());
}

std::string_view toString(DomainKind kind) {
  switch (kind) {
    case DomainKind::Robot:
      return "robot";
    case DomainKind::Team:
      return "team";
    case DomainKind::Field:
      return "field";
  }
  return "unknown";
}

std::string describe(const Domain& domain) {
  return std::string(toString(domain.kind)) + " domain " + std::to_string(domain.id);
}

}  // namespace omni::dds

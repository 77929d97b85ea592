#include "tactics/nmpc_stats.hpp"

#include <cstdio>
#include <fstream>

namespace omni::tactics {

std::string nmpcStatsJson(const core::NmpcFollower& f) {
  const core::SolveTimeStats& t = f.solveTimes();
  char line[512];
  std::snprintf(line, sizeof line,
                "{\"solves\":%llu,\"solve_ms_median\":%.3f,\"solve_ms_p99\":%.3f,"
                "\"solve_ms_max\":%.3f,\"solve_ms_mean\":%.3f,\"fallbacks\":%llu,"
                "\"timeouts\":%llu,\"failures\":%llu,\"skipped\":%llu}",
                static_cast<unsigned long long>(t.count()), t.median(), t.p99(), t.max(),
                t.mean(), static_cast<unsigned long long>(f.fallbacks()),
                static_cast<unsigned long long>(f.timeouts()),
                static_cast<unsigned long long>(f.failures()),
                static_cast<unsigned long long>(f.skipped()));
  return line;
}

bool writeNmpcStats(const core::NmpcFollower& f, const std::string& file) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) return false;
  out << nmpcStatsJson(f) << '\n';
  return static_cast<bool>(out);
}

}  // namespace omni::tactics

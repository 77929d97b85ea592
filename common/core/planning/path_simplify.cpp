#include "core/planning/path_simplify.hpp"

namespace omni::core {

std::vector<Vec2> simplifyPath(const std::vector<Vec2>& path, const ForbiddenZone& zone) {
  if (path.size() < 3) return path;
  std::vector<Vec2> out;
  out.push_back(path.front());
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && zone.segmentClear(path[i], path[j + 1])) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace omni::core

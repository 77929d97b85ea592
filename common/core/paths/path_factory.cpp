#include "core/paths/path_factory.hpp"

#include <stdexcept>
#include <string>

#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"
#include "core/paths/sinusoid_path.hpp"

namespace omni::core {

std::unique_ptr<Path> makeNamedPath(std::string_view name) {
  if (name == "eight") return std::make_unique<EightPath>(EightPath::pathFollowing());
  if (name == "eight-dribbling" || name == "eight-1.0") {
    return std::make_unique<EightPath>(EightPath::dribbling());
  }
  if (name == "sinusoid") return std::make_unique<SinusoidPath>();
  if (name == "circle") return std::make_unique<CirclePath>(Vec2::Zero(), 1.0);
  if (name == "line") return std::make_unique<LinePath>(Vec2(-2.0, 0.0), Vec2(2.0, 0.0));
  throw std::invalid_argument("makeNamedPath: unknown path '" + std::string(name) +
                              "'; valid names: eight, eight-dribbling (alias eight-1.0), "
                              "sinusoid, circle, line");
}

}  // namespace omni::core

#pragma once
// Reference paths by name, for configuration files and command lines.

#include <memory>
#include <string_view>

#include "core/paths/path.hpp"

namespace omni::core {

/// A new path for one of the names
///  "eight"            (4.27–4.28) x = 1.8 sin 2p, y = 1.2 sin p (ch. 4.4 path following),
///  "eight-dribbling"  ch. 7.4 x = 1.8 sin 2p, y = 1.0 sin p (alias "eight-1.0"),
///  "sinusoid"         ch. 7.4 x = p, y = sin 1.5p, one period centred on the origin,
///  "circle"           radius 1 m around the origin, counter-clockwise,
///  "line"             4 m along +x from (−2, 0) to (2, 0).
/// Throws std::invalid_argument listing the valid names for any other name.
std::unique_ptr<Path> makeNamedPath(std::string_view name);

}  // namespace omni::core

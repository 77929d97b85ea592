#include "core/control/translation_input.hpp"

#include <cmath>

namespace omni::core {

// (4.11)/(4.22) exponential approach angle
double exponentialApproachAngle(double gain, double lateral_distance) {
  return std::atan(-gain * lateral_distance);
}

// (3.22–3.23) world-frame translation input
Vec2 translationInput(double desired_speed, double direction) {
  return desired_speed * unitVector(direction);
}

}  // namespace omni::core

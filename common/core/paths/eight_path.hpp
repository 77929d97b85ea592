#pragma once
// The eight-shaped reference path of the path-following (ch. 4.4) and dribbling (ch. 7.4)
// experiments.

#include "core/paths/parametric_path.hpp"

namespace omni::core {

/// The closed figure eight x = a·sin 2p, y = b·sin p, p ∈ [0, 2π), parameterised by arc
/// length. It starts at the origin heading right and up (atan2(b, 2a)), runs the upper lobe
/// counter-clockwise, crosses the origin again at s = length()/2 heading right and down, and
/// runs the lower lobe clockwise. The lobes' left and right tips (p = π/4 + kπ/2) are turns
/// of radius b²/(8a): 0.1 m for the path-following eight, 0.07 m for the dribbling one.
class EightPath final : public ParametricPath {
 public:
  /// Throws std::invalid_argument unless both amplitudes are positive and finite.
  EightPath(double x_amplitude, double y_amplitude);

  /// (4.27–4.28) the path-following test path: x = 1.8 sin 2p, y = 1.2 sin p.
  static EightPath pathFollowing();
  /// The dribbling test path of ch. 7.4: x = 1.8 sin 2p, y = 1.0 sin p (smaller lobes).
  static EightPath dribbling();

  double xAmplitude() const { return x_amplitude_; }
  double yAmplitude() const { return y_amplitude_; }

 private:
  double x_amplitude_;
  double y_amplitude_;
};

}  // namespace omni::core

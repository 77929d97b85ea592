#pragma once
// Accumulates the path-following figures every experiment tool of the project reports, under
// the same names: max/RMS distance error, max/RMS orientation error, max wheel speed and the
// fraction of control cycles in which the wheel-speed limit cut the command.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace omni::eval {

class PathMetrics {
 public:
  /// One control cycle: distance to the path [m], orientation error [rad] (signed, wrapped),
  /// the largest |wheel speed| in the cycle [m/s] and whether the allocation saturated.
  void add(double distance_error, double orientation_error, double max_wheel_speed,
           bool saturated);

  std::size_t samples() const { return n_; }
  double maxDistanceError() const { return max_dist_; }
  double rmsDistanceError() const;
  double maxOrientationError() const { return max_orient_; }
  double rmsOrientationError() const;
  double maxWheelSpeed() const { return max_wheel_; }
  double saturatedFraction() const;

  /// The figures as (key, value) pairs with the project-wide key names, in a fixed order.
  std::vector<std::pair<std::string, double>> summary() const;

 private:
  std::size_t n_ = 0;
  std::size_t saturated_ = 0;
  double max_dist_ = 0.0, sum_sq_dist_ = 0.0;
  double max_orient_ = 0.0, sum_sq_orient_ = 0.0;
  double max_wheel_ = 0.0;
};

/// Median, 90th and 99th percentile and maximum of a sample set (nearest-rank); zeros if empty.
struct Percentiles {
  double median = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0, mean = 0.0;
};
Percentiles percentiles(std::vector<double> values);

}  // namespace omni::eval

#include "eval/path_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace omni::eval {

void PathMetrics::add(double distance_error, double orientation_error, double max_wheel_speed,
                      bool saturated) {
  const double d = std::abs(distance_error);
  const double o = std::abs(orientation_error);
  ++n_;
  if (saturated) ++saturated_;
  max_dist_ = std::max(max_dist_, d);
  sum_sq_dist_ += d * d;
  max_orient_ = std::max(max_orient_, o);
  sum_sq_orient_ += o * o;
  max_wheel_ = std::max(max_wheel_, std::abs(max_wheel_speed));
}

double PathMetrics::rmsDistanceError() const {
  return n_ ? std::sqrt(sum_sq_dist_ / static_cast<double>(n_)) : 0.0;
}

double PathMetrics::rmsOrientationError() const {
  return n_ ? std::sqrt(sum_sq_orient_ / static_cast<double>(n_)) : 0.0;
}

double PathMetrics::saturatedFraction() const {
  return n_ ? static_cast<double>(saturated_) / static_cast<double>(n_) : 0.0;
}

std::vector<std::pair<std::string, double>> PathMetrics::summary() const {
  return {{"max_distance_error_m", maxDistanceError()},
          {"rms_distance_error_m", rmsDistanceError()},
          {"max_orientation_error_rad", maxOrientationError()},
          {"rms_orientation_error_rad", rmsOrientationError()},
          {"max_wheel_speed_mps", maxWheelSpeed()},
          {"saturated_fraction", saturatedFraction()}};
}

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  const auto rank = [&](double q) {
    const auto idx = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::clamp<std::size_t>(idx, 1, values.size()) - 1];
  };
  p.median = rank(0.5);
  p.p90 = rank(0.9);
  p.p99 = rank(0.99);
  p.max = values.back();
  p.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  return p;
}

}  // namespace omni::eval

#include "field_sim/wheel_feedback.hpp"

#include <cmath>

namespace omni::field_sim {

WheelEncoders::WheelEncoders(double counts_per_metre, double speed_sigma)
    : counts_per_metre_(counts_per_metre), speed_sigma_(speed_sigma) {}

WheelFeedback WheelEncoders::update(const Eigen::Vector3d& travel, const Eigen::Vector3d& speeds,
                                    NoiseStream& noise) {
  WheelFeedback out;
  for (int i = 0; i < 3; ++i) {
    const auto w = static_cast<std::size_t>(i);
    const double exact = remainder_(i) + travel(i) * counts_per_metre_;
    const double whole = std::floor(exact);
    remainder_(i) = exact - whole;
    out.encoder_increments[w] = static_cast<std::int32_t>(whole);
    counts_[w] += static_cast<std::int64_t>(whole);
    out.speeds(i) = speeds(i) + noise.normal(speed_sigma_);
  }
  out.encoder_counts = counts_;
  return out;
}

}  // namespace omni::field_sim

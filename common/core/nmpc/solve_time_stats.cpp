#include "core/nmpc/solve_time_stats.hpp"

#include <algorithm>
#include <cmath>

namespace omni::core {

void SolveTimeStats::record(double ms) {
  if (!std::isfinite(ms) || ms < 0.0) ms = 0.0;
  const int bin = std::min(kBins - 1, static_cast<int>(ms / kSolveTimeBinMs));
  ++bins_[static_cast<std::size_t>(bin)];
  ++count_;
  max_ = std::max(max_, ms);
  sum_ += ms;
}

double SolveTimeStats::quantile(double q) const {
  if (count_ == 0) return 0.0;
  q = std::clamp(q, 0.0, 1.0);
  // The smallest bin whose cumulative count reaches ceil(q·count) (at least one sample).
  const auto target = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen >= target) return std::min(max_, (b + 1) * kSolveTimeBinMs);
  }
  return max_;
}

}  // namespace omni::core

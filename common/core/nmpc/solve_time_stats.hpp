#pragma once
// Running statistics of NMPC solve times in constant memory: a fixed-bin histogram gives the
// median and the 99th percentile to within one bin over any number of solves.

#include <array>
#include <cstdint>

namespace omni::core {

/// Solve-time statistics in milliseconds. Bins are kSolveTimeBinMs wide up to
/// kSolveTimeRangeMs; slower solves land in the last bin (the exact maximum is kept apart).
inline constexpr double kSolveTimeBinMs = 0.01;
inline constexpr double kSolveTimeRangeMs = 100.0;

class SolveTimeStats {
 public:
  /// Adds one solve time [ms]; negative or non-finite values count as 0.
  void record(double milliseconds);

  std::uint64_t count() const { return count_; }
  /// Quantile q ∈ [0, 1] as the upper edge of the bin that holds it (at most max()); 0 when
  /// empty.
  double quantile(double q) const;
  double median() const { return quantile(0.5); }
  double p99() const { return quantile(0.99); }
  double max() const { return max_; }
  double mean() const { return count_ == 0 ? 0.0 : sum_ / static_cast<double>(count_); }

 private:
  static constexpr int kBins = static_cast<int>(kSolveTimeRangeMs / kSolveTimeBinMs);
  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  double max_ = 0.0;
  double sum_ = 0.0;
};

}  // namespace omni::core

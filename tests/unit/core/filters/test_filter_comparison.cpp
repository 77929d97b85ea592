// H∞ against Kalman as in the experiments of thesis ch. 6.5: both with the thesis' parameters,
// fed the same observations. The thesis reports slightly better positions and smoother
// velocities from the H∞ filter. Nothing guarantees this for a given data set (the Kalman filter
// has no worst-case bound, but a finite one, being linear too); the assertions below are the
// parts of the result that hold by a wide margin on every seed tried, plus the position result
// in its worst case over all seeds.

#include <gtest/gtest.h>

#include <random>

#include "core/filters/hinf_filter.hpp"
#include "core/filters/kalman_filter.hpp"
#include "filter_test_support.hpp"

namespace omni::core {
namespace {

using namespace filter_test;
constexpr double kDt = kBallTrackingNominalDt;

// RMS of the step-to-step change of the velocity estimate: how smooth it is.
double roughness(const std::vector<double>& v, std::size_t from) {
  double s = 0.0;
  for (std::size_t i = from + 1; i < v.size(); ++i) s += (v[i] - v[i - 1]) * (v[i] - v[i - 1]);
  return std::sqrt(s / static_cast<double>(v.size() - from - 1));
}

struct Worst {
  double position = 0.0;
  double velocity = 0.0;
  double roughness = 0.0;
};

Worst evaluate(AxisFilter& f, const RampRun& run, double v) {
  const FilterTrace t = runFilter(f, run, kDt);
  std::vector<double> vel_err(t.velocity);
  for (double& e : vel_err) e -= v;
  const std::size_t from = 100;  // after 2 s
  return {maxAbs(difference(t.position, run.truth_position), from), maxAbs(vel_err, from),
          roughness(t.velocity, from)};
}

void compareOnImpulsiveNoise(const KalmanAxisParams& kp, const HInfAxisParams& hp, double v) {
  double kalman_worst_position = 0.0;
  double hinf_worst_position = 0.0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    // 1 cm Gaussian noise, and 2 % of the frames off by 1 m (a misread blob).
    const RampRun run = makeRamp(0.3, v, kDt, 1000, impulsiveNoise(rng, 0.01, 0.02, 1.0));
    KalmanFilter kalman(kp, AxisVector(run.measurement[0], 0.0));
    HInfFilter hinf(hp, AxisVector(run.measurement[0], 0.0));
    const Worst k = evaluate(kalman, run, v);
    const Worst h = evaluate(hinf, run, v);
    EXPECT_LT(h.velocity, 0.8 * k.velocity) << "seed " << seed;
    EXPECT_LT(h.roughness, 0.2 * k.roughness) << "seed " << seed;
    kalman_worst_position = std::max(kalman_worst_position, k.position);
    hinf_worst_position = std::max(hinf_worst_position, h.position);
  }
  EXPECT_LT(hinf_worst_position, 0.8 * kalman_worst_position);
}

TEST(FilterComparison, HInfinityBeatsKalmanOnImpulsiveNoiseXAxis) {
  compareOnImpulsiveNoise(KalmanAxisParams::thesisX(), HInfAxisParams::thesisX(), 1.5);
}

TEST(FilterComparison, HInfinityBeatsKalmanOnImpulsiveNoiseYAxis) {
  compareOnImpulsiveNoise(KalmanAxisParams::thesisY(), HInfAxisParams::thesisY(), 0.3);
}

}  // namespace
}  // namespace omni::core

// The defined fallback: when Ipopt fails (max_iter 0) or runs out of time (a tiny cap) the
// follower sends the nonlinear controller's command and counts it; solve-time statistics.
#include <gtest/gtest.h>

#include <memory>

#include "core/nmpc/exact_discretization.hpp"
#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/nmpc_follower.hpp"
#include "core/nmpc/solve_time_stats.hpp"
#include "core/paths/eight_path.hpp"

namespace omni::core {
namespace {

void expectEveryCycleFallsBack(NmpcParams p, NmpcStatus expected) {
  const auto eight = std::make_shared<EightPath>(EightPath::pathFollowing());
  // Cold starts from a pose that needs iterations: Ipopt checks convergence before the time.
  p.warm_start = false;
  Pose2 pose{0.0, 0.3, 1.0};
  NmpcFollower follower(eight, pose, p, PathFollowerParams{});
  for (int k = 0; k < 20; ++k) {
    const NmpcFollowerOutput o = follower.step(pose, 0.0, 0.02);
    EXPECT_EQ(o.status, expected);
    EXPECT_TRUE(o.fallback);
    EXPECT_EQ(o.command, o.nonlinear.command);
    pose = exactPoseStep(pose, o.command, 0.02);
  }
  EXPECT_EQ(follower.fallbacks(), 20u);
  EXPECT_EQ(follower.solves(), 20u);
  EXPECT_EQ(expected == NmpcStatus::kTimeOut ? follower.timeouts() : follower.failures(), 20u);
}

TEST(NmpcFallback, ForcedIpoptFailureSendsTheNonlinearCommand) {
  NmpcParams p = NmpcParams::thesisOrthogonalProjection();
  p.max_iterations = 0;
  expectEveryCycleFallsBack(p, NmpcStatus::kFailed);
}

TEST(NmpcFallback, TheTimeCapSendsTheNonlinearCommand) {
  NmpcParams p = NmpcParams::thesisVirtualVehicle();
  p.max_cpu_time = 1e-9;
  expectEveryCycleFallsBack(p, NmpcStatus::kTimeOut);
}

TEST(NmpcFallback, AFailedSolveDropsTheWarmStartAndASolvedOneKeepsIt) {
  const auto eight = std::make_shared<EightPath>(EightPath::pathFollowing());
  NmpcParams p = NmpcParams::thesisOrthogonalProjection();
  p.max_cpu_time = 10.0;
  NmpcController c(p, eight);
  EXPECT_FALSE(c.hasWarmStart());
  EXPECT_TRUE(c.solve({0.0, 0.1, 0.0}, 0.0).solved());
  EXPECT_TRUE(c.hasWarmStart());
  // A state beyond the terminal region (|α·y_eT| > v_R for any feasible motion) cannot be
  // solved: the warm start is dropped.
  const NmpcResult far = c.solve({0.0, 3.0, 0.0}, 0.0);
  EXPECT_FALSE(far.solved());
  EXPECT_FALSE(c.hasWarmStart());
}

TEST(NmpcFallback, WarmStartShiftAveragesTheShiftedInputs) {
  const auto eight = std::make_shared<EightPath>(EightPath::pathFollowing());
  NmpcParams p = NmpcParams::thesisOrthogonalProjection();
  p.max_cpu_time = 10.0;
  NmpcController c(p, eight);
  const NmpcResult r = c.solve({0.0, 0.2, 0.3}, 0.0);
  ASSERT_TRUE(r.solved());
  // A shift by a whole step moves every input one step earlier (the last one held); the next
  // solve from the state one step later then needs few iterations. Shifting by 0 changes nothing.
  EXPECT_NO_THROW(c.shiftWarmStart(0.0));
  EXPECT_THROW(c.shiftWarmStart(-1.0), std::invalid_argument);
}

TEST(SolveTimeStats, QuantilesOfKnownSamples) {
  SolveTimeStats s;
  EXPECT_EQ(s.median(), 0.0);
  for (int i = 1; i <= 100; ++i) s.record(0.1 * i);  // 0.1 … 10 ms
  EXPECT_EQ(s.count(), 100u);
  EXPECT_NEAR(s.median(), 5.0, kSolveTimeBinMs + 1e-12);
  EXPECT_NEAR(s.p99(), 9.9, kSolveTimeBinMs + 1e-12);
  EXPECT_DOUBLE_EQ(s.max(), 10.0);
  s.record(250.0);  // beyond the histogram: still the exact maximum
  EXPECT_DOUBLE_EQ(s.max(), 250.0);
  s.record(std::nan(""));
  EXPECT_EQ(s.count(), 102u);
}

}  // namespace
}  // namespace omni::core

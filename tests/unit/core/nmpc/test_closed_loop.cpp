// Closed loop on the kinematic model: from an offset start the NMPC follower brings the robot
// onto a straight line and keeps it close to the eight, for both formulations, with the
// delay compensation predicting a plant that applies each command one cycle late.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/kinematics/three_wheel.hpp"
#include "core/nmpc/exact_discretization.hpp"
#include "core/nmpc/nmpc_follower.hpp"
#include "core/paths/eight_path.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

constexpr double kCycle = 0.02;

struct LoopResult {
  double max_distance_after_settling = 0.0;
  double final_distance = 0.0;
  double max_wheel = 0.0;
  std::uint64_t fallbacks = 0;
};

// The robot integrates the command it received one cycle earlier (a one-cycle actuation delay);
// τ^c = one cycle predicts exactly that.
LoopResult run(const std::shared_ptr<const Path>& path, NmpcParams p, Pose2 pose, double seconds,
               double settle) {
  p.delay = kCycle;
  p.max_cpu_time = 10.0;  // behavioural test: never cut by time
  PathFollowerParams fb;
  fb.method = p.formulation == NmpcFormulation::kOrthogonalProjection
                  ? TranslationMethod::kOrthogonalProjection
                  : TranslationMethod::kVirtualVehicle;
  fb.rotation.k2 = 0.2;
  NmpcFollower follower(path, pose, p, fb);
  const RobotGeometry g = p.geometry;
  LoopResult out;
  Eigen::Vector3d applied = Eigen::Vector3d::Zero();
  std::optional<double> hint;
  const int steps = static_cast<int>(seconds / kCycle);
  for (int k = 0; k < steps; ++k) {
    const NmpcFollowerOutput o = follower.step(pose, applied.z(), kCycle);
    pose = exactPoseStep(pose, applied, kCycle);
    applied = o.command;
    out.max_wheel = std::max(out.max_wheel, inverseKinematicsRobot(g, o.command).cwiseAbs().maxCoeff());
    const PathProjection q = path->project(pose.position(), hint);
    hint = q.point.s;
    if (k * kCycle >= settle) {
      out.max_distance_after_settling =
          std::max(out.max_distance_after_settling, std::abs(q.signed_distance));
    }
    out.final_distance = std::abs(q.signed_distance);
  }
  out.fallbacks = follower.fallbacks();
  return out;
}

TEST(NmpcClosedLoop, ConvergesOntoAStraightLineFromAnOffsetStart) {
  const auto line = std::make_shared<LinePath>(Vec2(-1.0, 0.0), Vec2(8.0, 0.0));
  for (const NmpcParams& p :
       {NmpcParams::thesisOrthogonalProjection(), NmpcParams::thesisVirtualVehicle()}) {
    const LoopResult r = run(line, p, {-0.5, 0.4, 0.3}, 6.0, 3.0);
    EXPECT_LT(r.max_distance_after_settling, 0.03);
    EXPECT_LT(r.final_distance, 1e-3);
    EXPECT_EQ(r.fallbacks, 0u);
    EXPECT_LE(r.max_wheel, p.geometry.max_wheel_speed + 1e-6);
  }
}

TEST(NmpcClosedLoop, FollowsTheEightPathWithinTheThesisBound) {
  const auto eight = std::make_shared<EightPath>(EightPath::pathFollowing());
  for (const NmpcParams& p :
       {NmpcParams::thesisOrthogonalProjection(), NmpcParams::thesisVirtualVehicle()}) {
    // 0.3 m off the path at the start; one lap (≈ 10.4 m at 1 m/s) after 3 s of settling.
    const LoopResult r = run(eight, p, {0.0, 0.3, 0.0}, 14.0, 3.0);
    // The thesis' real robot stayed within 0.26 m (ch. 4.4); the kinematic model must do better.
    EXPECT_LT(r.max_distance_after_settling, 0.2);
    EXPECT_EQ(r.fallbacks, 0u);
    EXPECT_LE(r.max_wheel, p.geometry.max_wheel_speed + 1e-6);
  }
}

// Point E (not R) converges onto the path while dribbling (ch. 7.4), on a line and a circle.
TEST(NmpcClosedLoop, DribblingBringsPointEOntoThePath) {
  const std::shared_ptr<const Path> paths[] = {
      std::make_shared<LinePath>(Vec2(-1.0, 0.0), Vec2(8.0, 0.0)),
      std::make_shared<CirclePath>(Vec2(0.0, 0.0), 1.0)};
  for (const auto& path : paths) {
    NmpcParams p = NmpcParams::thesisDribbling(0.2);
    p.delay = kCycle;
    p.max_cpu_time = 10.0;
    PathFollowerParams fb;
    fb.rotation.k2 = 0.2;
    Pose2 pose{-0.5, 0.3, 0.3};
    NmpcFollower follower(path, pose, p, fb);
    Eigen::Vector3d applied = Eigen::Vector3d::Zero();
    double max_e = 0.0;
    std::optional<double> hint;
    for (int k = 0; k < 400; ++k) {
      const NmpcFollowerOutput o = follower.step(pose, applied.z(), kCycle);
      pose = exactPoseStep(pose, applied, kCycle);
      applied = o.command;
      const Vec2 e = pose.position() + 0.2 * unitVector(pose.theta);
      const PathProjection q = path->project(e, hint);
      hint = q.point.s;
      if (k * kCycle > 4.0) max_e = std::max(max_e, std::abs(q.signed_distance));
    }
    // Ch. 7.4 quotes < 0.1 m for point E on the real robot.
    EXPECT_LT(max_e, 0.05);
    EXPECT_EQ(follower.fallbacks(), 0u);
  }
}

}  // namespace
}  // namespace omni::core

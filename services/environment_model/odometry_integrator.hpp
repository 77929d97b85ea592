#pragma once
// Dead reckoning of the robot's own pose from robot/odometry increments, with a covariance that
// grows with the travelled distance, and the pose at any recent time: interpolated in a short
// history, or extrapolated a little beyond the latest odometry.
//
// Pose: each increment (Δx, Δy, Δθ) is the motion during its interval in the robot frame at
// the interval's start (idl/odometry.idl), so the new pose is the composition
//   pose ← pose ∘ Δ   (x += cos θ Δx − sin θ Δy, y += sin θ Δx + cos θ Δy, θ ← wrap(θ + Δθ)),
// exact for any increment; the integrator adds no approximation of its own. An increment with
// an interval of 0 (the board's first line after an initialisation) carries no motion.
//
// Extrapolation: a camera frame is usually newer than the latest odometry (in lockstep the
// board reports the motion up to tick k only when it answers the drive command of tick k, after
// the world model of tick k went out). estimateAt() then continues the latest increment's rate,
// Δ·(t − t_odo)/interval, linearly in all three components, for at most kMaxExtrapolationNs,
// and adds that extrapolated motion's covariance by the same model as an integrated increment.

// Covariance (over x, y, θ; world frame): the increment's error is modelled as zero-mean noise
// with variances proportional to what it covers, a random walk per travelled metre and per
// turned radian (d = |(Δx, Δy)|):
//   Q = diag(k_t d, k_t d, k_r |Δθ| + k_rt d)        (robot frame at the interval's start)
// and propagated to first order through the composition:
//   Σ ← F Σ Fᵀ + G Q Gᵀ,  F = ∂(pose ∘ Δ)/∂pose = [1 0 −(sθ Δx + cθ Δy); 0 1 cθ Δx − sθ Δy; 0 0 1],
//                          G = ∂(pose ∘ Δ)/∂Δ = blockdiag(R(θ), 1).
// So the position variance grows linearly with the distance driven (σ ∝ √d), and the heading
// uncertainty feeds the position uncertainty as the robot drives on (the F term). Standing
// still adds nothing. The start pose is taken as exact (Σ0 = 0): in simulation it is given,
// on the field it is where the robot was placed; vision localization (a later issue) is what
// will bound Σ.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "core/geometry/pose2.hpp"

namespace omni::environment_model {

/// The factors of Q above.
struct OdometryNoise {
  double translation = 1e-3;         ///< k_t [m²/m]: σ_xy ≈ 3.2 cm after 1 m
  double rotation = 1e-3;            ///< k_r [rad²/rad]: σ_θ ≈ 0.032 rad after 1 rad turned
  double rotation_per_metre = 1e-3;  ///< k_rt [rad²/m]: heading drift while translating
};

/// A pose with its covariance over (x, y, θ), world frame.
struct PoseEstimate {
  core::Pose2 pose;
  Eigen::Matrix3d covariance;
};

class OdometryIntegrator {
 public:
  /// Poses kept for estimateAt(): at 50 Hz, the last 1.28 s.
  static constexpr std::size_t kHistory = 64;
  /// Longest extrapolation beyond the latest odometry (five 20 ms cycles).
  static constexpr std::int64_t kMaxExtrapolationNs = 100'000'000;

  /// Throws std::invalid_argument for a non-finite start or a negative or non-finite factor.
  OdometryIntegrator(const core::Pose2& start, const OdometryNoise& noise);

  /// Adds the motion `increment` of the interval (stamp_ns − interval_ns, stamp_ns]. The caller
  /// has validated it (finite; interval ≥ 0, and 0 only with a zero increment; stamps
  /// increasing, or equal with an interval of 0).
  void integrate(const core::Pose2& increment, std::int64_t stamp_ns, std::int64_t interval_ns);

  const core::Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return covariance_; }
  /// Stamp of the latest increment; nullopt before the first one.
  std::optional<std::int64_t> stamp() const;
  /// The estimate at `stamp_ns`:
  /// - before the first odometry: the start pose (exact);
  /// - within the history: the two nearest poses linearly interpolated (the heading the short
  ///   way round), with the latest covariance (an upper bound);
  /// - after the latest odometry: extrapolated as described above;
  /// - nullopt for a time older than the history.
  std::optional<PoseEstimate> estimateAt(std::int64_t stamp_ns) const;

 private:
  /// Σ after the motion `increment` from `pose` (the model above).
  Eigen::Matrix3d propagate(const core::Pose2& pose, const Eigen::Matrix3d& sigma,
                            const core::Pose2& increment) const;

  core::Pose2 pose_;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Zero();
  OdometryNoise noise_;
  std::deque<std::pair<std::int64_t, core::Pose2>> history_;       // oldest first
  std::optional<std::pair<core::Pose2, std::int64_t>> last_rate_;  // increment, interval > 0
};

}  // namespace omni::environment_model

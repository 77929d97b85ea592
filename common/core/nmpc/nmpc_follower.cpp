#include "core/nmpc/nmpc_follower.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/kinematics/saturation.hpp"
#include "core/nmpc/exact_discretization.hpp"

namespace omni::core {

NmpcFollower::NmpcFollower(std::shared_ptr<const Path> path, const Pose2& start,
                           const NmpcParams& nmpc, const PathFollowerParams& fallback)
    : path_(path ? std::move(path)
                 : throw std::invalid_argument("NmpcFollower: path must not be null")),
      controller_(nmpc, path_),
      fallback_(path_, start, nmpc.geometry, fallback) {
  reset(path_, start);
}

void NmpcFollower::reset(const std::shared_ptr<const Path>& path, const Pose2& start) {
  if (path != path_) throw std::invalid_argument("NmpcFollower::reset: not the follower's path");
  const NmpcParams& p = controller_.params();
  fallback_.reset(path_, start);
  controller_.resetWarmStart();
  last_command_.setZero();
  reference_rate_ = 0.0;
  Vec2 point = start.position();
  if (p.dribbling) point += p.dribble_distance * unitVector(start.theta);
  reference_s_ = path_->project(point).point.s;
}

NmpcFollowerOutput NmpcFollower::step(const Pose2& pose, double measured_omega, double dt,
                                      bool solve) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument("NmpcFollower::step: dt must be finite and >= 0");
  }
  const NmpcParams& p = controller_.params();
  const bool virtual_vehicle = p.formulation == NmpcFormulation::kVirtualVehicle;
  NmpcFollowerOutput out;
  out.nonlinear = fallback_.step(pose, measured_omega, dt);
  if (!solve) {
    ++skipped_;
    out.status = NmpcStatus::kSkipped;
    out.fallback = false;
    out.command = out.nonlinear.command;
    if (virtual_vehicle) {
      reference_s_ = path_->normalize(reference_s_ + reference_rate_ * dt);
    }
    controller_.shiftWarmStart(dt);
    last_command_ = out.command;
    out.s = virtual_vehicle ? reference_s_ : out.nonlinear.s;
    out.lateral_error = out.nonlinear.lateral_error;
    return out;
  }

  // (ch. 5.5.3) solve for the state τ^c ahead.
  out.solved_state = exactPoseStep(pose, last_command_, p.delay);
  const double reference = virtual_vehicle ? reference_s_ + reference_rate_ * p.delay
                                           : reference_s_;
  out.solved_reference = reference;
  const NmpcResult r = controller_.solve(out.solved_state, reference);
  out.status = r.status;
  out.iterations = r.iterations;
  out.solve_ms = 1e3 * r.solve_time;
  times_.record(out.solve_ms);

  if (r.solved()) {
    out.command = allocateSaturation(p.geometry, r.command, MotionPriority::kTranslation).velocity;
    if (virtual_vehicle) {
      reference_rate_ = r.s_dot;
      reference_s_ = path_->normalize(reference_s_ + r.s_dot * dt);
    } else {
      reference_s_ = r.reference_s;
    }
    controller_.shiftWarmStart(dt);
  } else {
    ++fallbacks_;
    if (r.status == NmpcStatus::kTimeOut) {
      ++timeouts_;
    } else {
      ++failures_;
    }
    out.fallback = true;
    out.command = out.nonlinear.command;
    reference_s_ = out.nonlinear.s;
    reference_rate_ = out.nonlinear.s_dot;
  }
  last_command_ = out.command;
  out.s = virtual_vehicle ? reference_s_ : out.nonlinear.s;
  out.lateral_error = out.nonlinear.lateral_error;
  return out;
}

}  // namespace omni::core

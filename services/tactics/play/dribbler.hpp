#pragma once
// Dribbler: carrying the held ball with the dribbling control of thesis ch. 7.3.
//
// Point E = R + L·(cos θ, sin θ) (core::PointE) is the ball's desired centre. Translation: E
// follows the planned route (core's grid planner from E to the target; the raw cell path as a
// PolylinePath with the ch. 7.5.4 tangent/curvature smoothing) with the orthogonal-projection
// law (4.11) at v_d (core::OrthogonalProjectionController), slowing down to stop at the
// target. Rotation: θ_d = θ_P + k_θ·c·v_d² (7.23, core::DribbleOrientation) at Q, tracked by the
// rotation PD. The robot's own velocity follows from E's by the inverse of (7.7–7.8)
// (PointE::robotVelocity); Motion ramps it with the gentle dribble acceleration (braking
// harder than the carpet brakes the ball loses it forwards) and keeps the wheels in limit.
// The route is re-planned when the target moves by more than kReplanDistance, E leaves the
// route by more than kReplanDeviation, or every kReplanPeriodNs of stamp time.
// aim(): turns the robot about E (the ball stays where it is while the robot swings round
// it) towards a heading, pushing gently forward, to shoot or pass.

#include <cstdint>
#include <memory>
#include <optional>

#include "core/control/orthogonal_projection.hpp"
#include "core/dribbling/dribble_orientation.hpp"
#include "core/dribbling/point_e.hpp"
#include "core/paths/path.hpp"
#include "tactics/play/motion.hpp"
#include "tactics/play/navigator.hpp"

namespace omni::tactics::play {

inline constexpr double kReplanDistance = 0.3;       ///< [m]
inline constexpr double kReplanDeviation = 0.4;      ///< [m]
inline constexpr std::int64_t kReplanPeriodNs = 500'000'000;
inline constexpr double kAimTurnRate = 2.0;          ///< [rad/s] turning with the ball
inline constexpr double kAimPush = 0.15;             ///< [m/s] forward push while turning

struct DribbleStep {
  MotionCommand command;
  double path_heading = 0.0;  ///< θ_P at E's reference point
  bool planned = false;       ///< the route avoids the obstacles (false: straight fallback)
  bool arrived = false;       ///< E is at the target
};

class Dribbler {
 public:
  explicit Dribbler(const PlayParams& params);

  DribbleStep dribble(const Situation& s, const Vec2& target, Navigator& navigator,
                      const Motion& motion);
  MotionCommand aim(const Situation& s, double heading, const Motion& motion);
  /// Forget the route (the ball was lost).
  void reset();

  const core::PointE& pointE() const { return e_; }

 private:
  PlayParams params_;
  core::PointE e_;
  core::OrthogonalProjectionController op_;
  core::DribbleOrientation orientation_;
  std::shared_ptr<const core::Path> path_;
  std::optional<double> hint_;
  Vec2 path_target_ = Vec2::Zero();
  std::int64_t planned_ns_ = 0;
  bool planned_ = false;
};

}  // namespace omni::tactics::play

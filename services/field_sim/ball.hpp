#pragma once
// The ball on the carpet: rolling friction and bounces.

#include "core/geometry/pose2.hpp"

namespace omni::field_sim {

using core::Vec2;

/// Ball centre and velocity in the world frame.
struct BallState {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
};

/// Rolling friction as a constant deceleration a ≥ 0 against the velocity, integrated exactly
/// over dt: a ball stops after v/a seconds, v²/(2a) metres, and then stays.
BallState rollFreely(const BallState& ball, double deceleration, double dt);

/// The ball's velocity after hitting a surface that moves at surface_velocity, with unit
/// normal n pointing from the surface towards the ball: if the ball approaches, the normal
/// relative speed is reversed and scaled by the restitution e; the tangential part is kept.
/// A ball that already separates is returned unchanged.
Vec2 bounceVelocity(const Vec2& velocity, const Vec2& surface_velocity, const Vec2& n,
                    double restitution);

}  // namespace omni::field_sim

#pragma once
// environment_model's configuration section.
//
//   environment_model.start_pose          [x, y, theta] [m, m, rad], default [0, 0, 0]: where
//                                         odometry starts (the simulation launcher sets it with
//                                         --set environment_model.start_pose=[x, y, theta])
//   environment_model.odometry_noise      [k_t m²/m, k_r rad²/rad, k_rt rad²/m], default
//                                         [0.001, 0.001, 0.001]: the pose covariance model
//                                         (odometry_integrator.hpp)
//   environment_model.ball_filter         hinf | kalman, default hinf (thesis ch. 6.3 / 6.2,
//                                         parameters of ch. 6.5)
//   environment_model.measurement_noise   [σ_x, σ_y] [m], optional: the Kalman filter's
//                                         measurement standard deviation σ_v per axis
//                                         (σ_v² of (6.2)); absent: the thesis' σ_v² = 0.0001.
//                                         The H∞ filter keeps its design weights.
//   environment_model.ball_timeout        [s], default 1: a ball not seen for this long is
//                                         invalid; its confidence decays linearly until then
//   environment_model.ball_gate           [m], default 1: candidates farther from the
//                                         prediction of an established track are ignored
//   environment_model.field_bounds        [half length, half width] [m], default [10, 7] (MSL:
//                                         18 × 12 m, walls 1 m out): the ball estimate stays
//                                         within |x|, |y| ≤ these; candidates more than 1 m
//                                         beyond are ignored
//   environment_model.ball_max_speed      [m/s], default 12: the published ball speed limit
//                                         (kicks reach 10 m/s); a filter 1.5 times faster has
//                                         diverged and is reset
//   environment_model.max_obstacles       default 10: obstacles reported at most

#include "environment_model/environment_model.hpp"
#include "frame/config.hpp"
#include "frame/frame_keys.hpp"

namespace omni::environment_model {

void declareConfig(frame::ConfigSchema& schema);
EnvironmentModelParams paramsFromConfig(const frame::Config& config,
                                        const frame::FrameSettings& frame);

}  // namespace omni::environment_model

#pragma once
// tactics' configuration section.
//
//   tactics.path               eight | eight-dribbling | sinusoid | circle | line, default eight
//                              (core/paths/path_factory.hpp)
//   tactics.path_file          optional: a CSV file of x,y waypoints [m] (core's
//                              parseWaypointsCsv format) followed as a smoothed polyline;
//                              instead of tactics.path, giving both is an error
//   tactics.path_closed        default false: the path_file's polyline is a loop
//   tactics.controller         op | vv | nmpc-op | nmpc-vv, default op: orthogonal
//                              projection (4.11) or Virtual Vehicle (4.22–4.23), or the NMPC of
//                              ch. 5 in that formulation (core/nmpc, thesis parameters of
//                              ch. 5.6) with the ch. 4 controller as its fallback
//   tactics.nmpc_horizon       N = T_p/τ = T_c/τ in [1, 20], default 3 (the thesis')
//   tactics.nmpc_tau           τ [s] in [0.01, 1], default 0.2 (the thesis')
//   tactics.nmpc_delay         τ^c [s] of the delay compensation (ch. 5.5.3) in [0, 1], default
//                              kDefaultNmpcDelay (0.04; see there why not the thesis' 0.25)
//   tactics.nmpc_time_cap      longest solve [s] in [0.001, 1], default 0.015 (< the 20 ms
//                              cycle); a slower solve sends the fallback's command
//   tactics.nmpc_hessian       exact | lbfgs, default exact (faster at N = 3, bench_core_nmpc)
//   tactics.nmpc_stats_file    optional: at exit, the solve statistics as one JSON object
//                              (nmpc_stats.hpp) — how omni-experiment reads them
//   tactics.speed              v_d [m/s] in [0, 2.2], default 1.0
//   tactics.path_gain          [1/m], default 2.5: k of (4.11) (op) and k1 of (4.22) (vv)
//   tactics.rotation_gains     [k1 1/s, k2 s], default [4.15, 0.2] (4.25); k2 > 0.0515. The
//                              thesis' k2 = 3 chatters in this chain (kDefaultRotationK2)
//   tactics.orientation        constant | dynamic, default constant: θ_d = orientation_angle,
//                              or θ_d = θ_P + a·c·v_d² (4.29, a = 0.9)
//   tactics.orientation_angle  θ_d [rad] in [−π, π] for constant orientation, default 0
//   tactics.base               field_player | goalkeeper, default field_player: the wheel
//                              geometry (L_w 0.195 m or 0.21 m, δ 30°, wheel limit 1.9 m/s)
// The wheel limit and geometry match robot_server's board; tactics keeps every command inside
// them.
//
// Play mode (services/tactics/play, tactics.mode: play):
//   tactics.mode               path | play, default path: follow the reference path above, or
//                              play the game (referee/state, team/mates; play/player.hpp)
//   tactics.goalkeeper_id      0..8, default 1: the team's goalkeeper; 0: none (1 v 0)
//   tactics.max_speed          go-to speed cap [m/s] in [0.2, 2.2], default 1.8
//   tactics.dribble_speed      v_d of point E while dribbling [m/s] in [0.1, 2], default 1.0
//   tactics.dribble_gain       k_θ of (7.22) [rad s²/m] in [0, 2], default 0.2 (ch. 7.4)
//   tactics.ball_distance      L of point E [m] in [0.15, 0.5], default 0.29 (field_sim's
//                              indentation floor: 0.25 + 0.11 − 0.073)
//   tactics.approach_distance  approach point behind the ball [m] in [0.4, 2], default 0.6
//   tactics.shoot_range        shoot from at most this far from the goal [m] in [1, 10], 5
//   tactics.shoot_strength     kick strength of a shot, 1..128, default 110
//   tactics.pass_strength_max  strongest pass, 1..128, default 80 (weaker when closer)
//   tactics.clear_strength     the goalkeeper's clearance, 1..128, default 80
//   tactics.set_piece_distance opponents' distance at set pieces [m] in [3, 6], default 3.3
//   tactics.drop_ball_distance everyone's distance at a drop ball [m] in [1, 3], default 1.2
//   tactics.restart_wait       opponent restart: keep the distance at most this long [s] in
//                              [0.5, 30], default 7
//   tactics.role_margin        a new role assignment must be this much cheaper [m], default 0.5
//   tactics.role_hold          ... for this long [s] in [0, 5], default 0.5
// tactics.base and tactics.rotation_gains apply to play mode too.

#include <optional>
#include <string>

#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "tactics/play/play_params.hpp"
#include "tactics/tactics.hpp"

namespace omni::tactics {

void declareConfig(frame::ConfigSchema& schema);
/// Builds the parameters, reading tactics.path_file if given. Throws frame::ConfigError for an
/// unreadable or malformed path file, both path and path_file given, or gains the follower
/// rejects.
TacticsParams paramsFromConfig(const frame::Config& config, const frame::FrameSettings& frame);
/// tactics.nmpc_stats_file, if given.
std::optional<std::string> nmpcStatsFileFromConfig(const frame::Config& config);

enum class TacticsMode { kPath, kPlay };
TacticsMode modeFromConfig(const frame::Config& config);
/// Play mode's parameters. Throws frame::ConfigError for rotation gains outside ch. 4.3's bound.
play::PlayParams playParamsFromConfig(const frame::Config& config,
                                      const frame::FrameSettings& frame);

}  // namespace omni::tactics

#pragma once
// tactics' configuration section.
//
//   tactics.path               eight | eight-dribbling | sinusoid | circle | line, default eight
//                              (core/paths/path_factory.hpp)
//   tactics.path_file          optional: a CSV file of x,y waypoints [m] (core's
//                              parseWaypointsCsv format) followed as a smoothed polyline;
//                              instead of tactics.path, giving both is an error
//   tactics.path_closed        default false: the path_file's polyline is a loop
//   tactics.controller         op | vv, default op: orthogonal projection (4.11) or
//                              Virtual Vehicle (4.22–4.23)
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

#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "tactics/tactics.hpp"

namespace omni::tactics {

void declareConfig(frame::ConfigSchema& schema);
/// Builds the parameters, reading tactics.path_file if given. Throws frame::ConfigError for an
/// unreadable or malformed path file, both path and path_file given, or gains the follower
/// rejects.
TacticsParams paramsFromConfig(const frame::Config& config, const frame::FrameSettings& frame);

}  // namespace omni::tactics

#include "tactics/tactics_config.hpp"

#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/control/rotation_pd.hpp"
#include "core/dribbling/dribble_orientation.hpp"
#include "core/paths/path_factory.hpp"
#include "core/paths/waypoints_csv.hpp"

namespace omni::tactics {
namespace {

[[noreturn]] void fail(const frame::Config& config, const std::string& key, std::string problem) {
  throw frame::ConfigError(config.source(), std::nullopt, key, std::move(problem));
}

std::shared_ptr<const core::Path> loadPathFile(const frame::Config& config, const std::string& file,
                                               bool closed) {
  std::ifstream in(file);
  if (!in) fail(config, "tactics.path_file", "cannot read '" + file + "'");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return core::makePolylineFromCsv(text.str(), closed);
  } catch (const std::invalid_argument& e) {
    fail(config, "tactics.path_file", file + ": " + e.what());
  }
}

// The thesis' NMPC parameters (ch. 5.6) with the keys' horizon, timing and orientation; the
// fallback is the follower configured above. (4.29)'s coefficient is the thesis' NMPC one:
// 0.9 for orthogonal projection (fig. 5.5), 0.5 for Virtual Vehicle (fig. 5.7).
core::NmpcParams nmpcParamsFromConfig(const frame::Config& config, const TacticsParams& p) {
  const frame::ConfigSection c = config.section("tactics");
  const bool vv = c.get<std::string>("controller") == "nmpc-vv";
  core::NmpcParams n =
      vv ? core::NmpcParams::thesisVirtualVehicle() : core::NmpcParams::thesisOrthogonalProjection();
  n.geometry = p.geometry;
  n.desired_speed = c.get<double>("speed");
  n.horizon_steps = n.control_steps = c.get<int>("nmpc_horizon");
  n.tau = c.get<double>("nmpc_tau");
  n.delay = c.get<double>("nmpc_delay");
  n.max_cpu_time = c.get<double>("nmpc_time_cap");
  n.hessian = c.get<std::string>("nmpc_hessian") == "lbfgs" ? core::NmpcHessian::kLimitedMemory
                                                            : core::NmpcHessian::kExact;
  n.orientation = p.follower.orientation;
  n.constant_orientation = p.follower.constant_orientation;
  try {
    core::validate(n);
  } catch (const std::invalid_argument& e) {
    fail(config, "tactics.controller", e.what());
  }
  return n;
}

void declarePlayConfig(frame::ConfigSchema& s) {
  s.choice("tactics.mode", {"path", "play"}, "follow the reference path, or play the game")
      .defaults("path");
  s.integer("tactics.goalkeeper_id", "play: the team's goalkeeper robot; 0: none")
      .range(0, 8)
      .defaults(1);
  s.number("tactics.max_speed", "play: go-to speed cap [m/s]").range(0.2, 2.2).defaults(1.8);
  s.number("tactics.dribble_speed", "play: v_d of point E while dribbling [m/s]")
      .range(0.1, 2.0)
      .defaults(1.0);
  s.number("tactics.dribble_gain", "play: k_theta of (7.22) [rad s^2/m]")
      .range(0.0, 2.0)
      .defaults(core::kThesisDribbleOrientationGain);
  s.number("tactics.ball_distance", "play: L of point E, robot centre to held ball [m]")
      .range(0.15, 0.5)
      .defaults(0.29);
  s.number("tactics.approach_distance", "play: approach point behind the ball [m]")
      .range(0.4, 2.0)
      .defaults(0.6);
  s.number("tactics.shoot_range", "play: shoot from at most this far from the goal [m]")
      .range(1.0, 10.0)
      .defaults(5.0);
  s.integer("tactics.shoot_strength", "play: kick strength of a shot").range(1, 128).defaults(110);
  s.integer("tactics.pass_strength_max", "play: strongest pass").range(1, 128).defaults(80);
  s.integer("tactics.clear_strength", "play: goalkeeper's clearance").range(1, 128).defaults(80);
  s.number("tactics.set_piece_distance", "play: distance from the ball at opponent set pieces [m]")
      .range(3.0, 6.0)
      .defaults(3.3);
  s.number("tactics.drop_ball_distance", "play: distance from the ball at a drop ball [m]")
      .range(1.0, 3.0)
      .defaults(1.2);
  s.number("tactics.restart_wait", "play: longest wait at an opponent restart [s]")
      .range(0.5, 30.0)
      .defaults(7.0);
  s.number("tactics.role_margin", "play: cost margin of a role change [m]")
      .range(0.0, 5.0)
      .defaults(0.5);
  s.number("tactics.role_hold", "play: a better assignment must last this long [s]")
      .range(0.0, 5.0)
      .defaults(0.5);
}

}  // namespace

void declareConfig(frame::ConfigSchema& s) {
  s.choice("tactics.path", {"eight", "eight-dribbling", "sinusoid", "circle", "line"},
           "reference path by name")
      .defaults("eight");
  s.text("tactics.path_file", "CSV file of x,y waypoints to follow instead of tactics.path")
      .optional();
  s.flag("tactics.path_closed", "the path_file's waypoints form a loop").defaults(false);
  s.choice("tactics.controller", {"op", "vv", "nmpc-op", "nmpc-vv"},
           "path following: orthogonal projection or virtual vehicle (ch. 4), or the NMPC of "
           "ch. 5 in either formulation")
      .defaults("op");
  s.integer("tactics.nmpc_horizon", "nmpc: N = T_p/tau = T_c/tau").range(1, core::kMaxHorizonSteps).defaults(3);
  s.number("tactics.nmpc_tau", "nmpc: prediction sampling time tau [s]").range(0.01, 1.0).defaults(0.2);
  s.number("tactics.nmpc_delay", "nmpc: delay compensation tau^c [s] (ch. 5.5.3)")
      .range(0.0, 1.0)
      .defaults(kDefaultNmpcDelay);
  s.number("tactics.nmpc_time_cap", "nmpc: longest solve before the fallback [s]")
      .range(0.001, 1.0)
      .defaults(0.015);
  s.choice("tactics.nmpc_hessian", {"exact", "lbfgs"}, "nmpc: Ipopt's Hessian").defaults("exact");
  s.text("tactics.nmpc_stats_file", "nmpc: write the solve statistics as JSON here at exit")
      .optional();
  s.number("tactics.speed", "desired speed v_d [m/s]").range(0.0, 2.2).defaults(1.0);
  s.number("tactics.path_gain", "k of (4.11) for op, k1 of (4.22) for vv [1/m]")
      .range(0.01, 100.0)
      .defaults(2.5);
  s.numbers("tactics.rotation_gains", "rotation PD k1 [1/s], k2 [s] of (4.25)")
      .length(2)
      .atLeast(0.0)
      .defaults(std::vector<double>{kDefaultRotationK1, kDefaultRotationK2});
  s.choice("tactics.orientation", {"constant", "dynamic"},
           "desired orientation: constant angle, or led by the path curvature (4.29)")
      .defaults("constant");
  s.number("tactics.orientation_angle", "constant desired orientation [rad]")
      .range(-std::numbers::pi, std::numbers::pi)
      .defaults(0.0);
  s.choice("tactics.base", {"field_player", "goalkeeper"}, "wheel geometry of the robot base")
      .defaults("field_player");
  declarePlayConfig(s);
}

TacticsParams paramsFromConfig(const frame::Config& config, const frame::FrameSettings& frame) {
  const frame::ConfigSection c = config.section("tactics");
  TacticsParams p;
  p.team = frame.team_slot;
  p.robot = frame.robot;

  if (const auto file = c.find<std::string>("path_file")) {
    if (config.origin("tactics.path") != "default") {
      fail(config, "tactics.path_file", "give either tactics.path or tactics.path_file");
    }
    p.path = loadPathFile(config, *file, c.get<bool>("path_closed"));
  } else {
    p.path = core::makeNamedPath(c.get<std::string>("path"));
  }

  p.geometry = c.get<std::string>("base") == "goalkeeper" ? core::RobotGeometry::goalkeeper()
                                                          : core::RobotGeometry::fieldPlayer();
  core::PathFollowerParams& f = p.follower;
  const std::string controller = c.get<std::string>("controller");
  f.method = controller == "vv" || controller == "nmpc-vv"
                 ? core::TranslationMethod::kVirtualVehicle
                 : core::TranslationMethod::kOrthogonalProjection;
  const double speed = c.get<double>("speed");
  const double gain = c.get<double>("path_gain");
  f.orthogonal_projection.desired_speed = speed;
  f.orthogonal_projection.gain = gain;
  f.virtual_vehicle.desired_speed = speed;
  f.virtual_vehicle.k1 = gain;
  const auto gains = c.get<std::vector<double>>("rotation_gains");
  if (!(gains[0] > 0.0)) fail(config, "tactics.rotation_gains", "k1 must be > 0");
  if (!(gains[1] > core::kMinStableDerivativeGain)) {
    fail(config, "tactics.rotation_gains",
         "k2 must be > " + std::to_string(core::kMinStableDerivativeGain) +
             " (the stability condition of ch. 4.3)");
  }
  f.rotation.k1 = gains[0];
  f.rotation.k2 = gains[1];
  f.orientation = c.get<std::string>("orientation") == "dynamic" ? core::OrientationMode::kCurvature
                                                                 : core::OrientationMode::kConstant;
  f.constant_orientation = c.get<double>("orientation_angle");
  if (controller.starts_with("nmpc-")) p.nmpc = nmpcParamsFromConfig(config, p);
  return p;
}

std::optional<std::string> nmpcStatsFileFromConfig(const frame::Config& config) {
  return config.section("tactics").find<std::string>("nmpc_stats_file");
}

TacticsMode modeFromConfig(const frame::Config& config) {
  return config.get<std::string>("tactics.mode") == "play" ? TacticsMode::kPlay
                                                          : TacticsMode::kPath;
}

play::PlayParams playParamsFromConfig(const frame::Config& config,
                                      const frame::FrameSettings& frame) {
  const TacticsParams path = paramsFromConfig(config, frame);  // base, gains (validated)
  const frame::ConfigSection c = config.section("tactics");
  const auto seconds = [](double s) { return static_cast<std::int64_t>(s * 1e9); };
  play::PlayParams p;
  p.team = frame.team_slot;
  p.robot = frame.robot;
  p.geometry = path.geometry;
  p.rotation_k1 = path.follower.rotation.k1;
  p.rotation_k2 = path.follower.rotation.k2;
  p.goalkeeper_id = c.get<int>("goalkeeper_id");
  p.max_speed = c.get<double>("max_speed");
  p.dribble_speed = c.get<double>("dribble_speed");
  p.dribble_orientation_gain = c.get<double>("dribble_gain");
  p.ball_distance = c.get<double>("ball_distance");
  p.approach_distance = c.get<double>("approach_distance");
  p.shoot_range = c.get<double>("shoot_range");
  p.shoot_strength = c.get<int>("shoot_strength");
  p.max_pass_strength = c.get<int>("pass_strength_max");
  p.clear_strength = c.get<int>("clear_strength");
  p.set_piece_distance = c.get<double>("set_piece_distance");
  p.drop_ball_distance = c.get<double>("drop_ball_distance");
  p.restart_wait_ns = seconds(c.get<double>("restart_wait"));
  p.role_margin = c.get<double>("role_margin");
  p.role_hold_ns = seconds(c.get<double>("role_hold"));
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    fail(config, "tactics", e.what());
  }
  return p;
}

}  // namespace omni::tactics

#include "tactics/tactics_config.hpp"

#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/control/rotation_pd.hpp"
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

}  // namespace

void declareConfig(frame::ConfigSchema& s) {
  s.choice("tactics.path", {"eight", "eight-dribbling", "sinusoid", "circle", "line"},
           "reference path by name")
      .defaults("eight");
  s.text("tactics.path_file", "CSV file of x,y waypoints to follow instead of tactics.path")
      .optional();
  s.flag("tactics.path_closed", "the path_file's waypoints form a loop").defaults(false);
  s.choice("tactics.controller", {"op", "vv"},
           "path following: orthogonal projection or virtual vehicle")
      .defaults("op");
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
  f.method = c.get<std::string>("controller") == "vv"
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
  return p;
}

}  // namespace omni::tactics

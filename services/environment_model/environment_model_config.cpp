#include "environment_model/environment_model_config.hpp"

#include <string>
#include <vector>

namespace omni::environment_model {

void declareConfig(frame::ConfigSchema& s) {
  s.numbers("environment_model.start_pose", "odometry start pose [x, y, theta] (m, m, rad)")
      .length(3)
      .defaults(std::vector<double>{0.0, 0.0, 0.0});
  s.numbers("environment_model.odometry_noise",
            "pose covariance growth k_t [m^2/m], k_r [rad^2/rad], k_rt [rad^2/m]")
      .length(3)
      .atLeast(0.0)
      .defaults(std::vector<double>{1e-3, 1e-3, 1e-3});
  s.choice("environment_model.ball_filter", {"hinf", "kalman"},
           "ball filter: hinf = H-infinity (ch. 6.3), kalman = Kalman (ch. 6.2)")
      .defaults("hinf");
  s.numbers("environment_model.measurement_noise",
            "Kalman filter: ball position standard deviation x, y [m] (absent: thesis values)")
      .length(2)
      .range(1e-4, 1.0)
      .optional();
  s.number("environment_model.ball_timeout", "a ball not seen for this long is lost [s]")
      .range(0.02, 10.0)
      .defaults(1.0);
  s.number("environment_model.ball_gate",
           "candidates farther from an established track's prediction are ignored [m]")
      .range(0.05, 20.0)
      .defaults(1.0);
  s.numbers("environment_model.field_bounds",
            "half length and half width of the area within the walls [m]: ball estimates stay "
            "inside, candidates beyond it by more than 1 m are ignored")
      .length(2)
      .range(0.5, 100.0)
      .defaults(std::vector<double>{10.0, 7.0});
  s.number("environment_model.ball_max_speed", "published ball speed limit [m/s]")
      .range(1.0, 50.0)
      .defaults(12.0);
  s.integer("environment_model.max_obstacles", "obstacles reported at most")
      .range(0, 64)
      .defaults(10);
}

EnvironmentModelParams paramsFromConfig(const frame::Config& config,
                                        const frame::FrameSettings& frame) {
  const frame::ConfigSection c = config.section("environment_model");
  EnvironmentModelParams p;
  p.team = frame.team_slot;
  p.robot = frame.robot;
  const auto start = c.get<std::vector<double>>("start_pose");
  p.start_pose = {start[0], start[1], start[2]};
  const auto noise = c.get<std::vector<double>>("odometry_noise");
  p.odometry_noise = {noise[0], noise[1], noise[2]};
  p.ball.tracker.kind = c.get<std::string>("ball_filter") == "kalman"
                            ? core::FilterKind::kKalman
                            : core::FilterKind::kHInfinity;
  if (const auto sigma = c.find<std::vector<double>>("measurement_noise")) {
    p.ball.tracker.kalman_x.measurement_variance = (*sigma)[0] * (*sigma)[0];
    p.ball.tracker.kalman_y.measurement_variance = (*sigma)[1] * (*sigma)[1];
  }
  p.ball.timeout_s = c.get<double>("ball_timeout");
  p.ball.gate_m = c.get<double>("ball_gate");
  const auto bounds = c.get<std::vector<double>>("field_bounds");
  p.ball.bounds = {bounds[0], bounds[1]};
  p.ball.max_speed = c.get<double>("ball_max_speed");
  p.max_obstacles = static_cast<std::size_t>(c.get<int>("max_obstacles"));
  return p;
}

}  // namespace omni::environment_model

#include "image_server/image_server_config.hpp"

namespace omni::image_server {

void declareConfig(frame::ConfigSchema& schema) {
  schema.choice("image_server.source", {"sim"}, "camera: sim = the simulator's features")
      .defaults("sim");
}

ImageServerParams paramsFromConfig(const frame::Config& /*config*/,
                                   const frame::FrameSettings& frame) {
  // image_server.source has a single value today, so it selects nothing yet.
  ImageServerParams params;
  params.team = frame.team_slot;
  params.robot = frame.robot;
  return params;
}

}  // namespace omni::image_server

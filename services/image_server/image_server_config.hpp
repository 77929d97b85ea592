#pragma once
// image_server's configuration section.
//
//   image_server.source   the camera: `sim` (the simulator's features, sim/sensing and sim/tick
//                         on the field domain), default sim. The command-line flag --sim selects
//                         it too. Real cameras (V4L) come with a later issue and will add their
//                         value to this list.

#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "image_server/image_server.hpp"

namespace omni::image_server {

void declareConfig(frame::ConfigSchema& schema);
ImageServerParams paramsFromConfig(const frame::Config& config, const frame::FrameSettings& frame);

}  // namespace omni::image_server

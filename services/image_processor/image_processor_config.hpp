#pragma once
// image_processor's configuration section.
//
//   image_processor.min_confidence   number in [0, 1], default 0: candidates (balls, obstacles,
//                                    line points) below it are not passed on; 0 keeps all

#include "frame/config.hpp"
#include "frame/frame_keys.hpp"
#include "image_processor/image_processor.hpp"

namespace omni::image_processor {

void declareConfig(frame::ConfigSchema& schema);
ImageProcessorParams paramsFromConfig(const frame::Config& config,
                                      const frame::FrameSettings& frame);

}  // namespace omni::image_processor

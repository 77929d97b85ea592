#include "image_processor/image_processor_config.hpp"

namespace omni::image_processor {

void declareConfig(frame::ConfigSchema& schema) {
  schema
      .number("image_processor.min_confidence",
              "candidates with a lower confidence are not passed on (0 keeps all)")
      .range(0.0, 1.0)
      .defaults(0.0);
}

ImageProcessorParams paramsFromConfig(const frame::Config& config,
                                      const frame::FrameSettings& frame) {
  ImageProcessorParams params;
  params.robot = frame.robot;
  params.min_confidence = config.get<double>("image_processor.min_confidence");
  return params;
}

}  // namespace omni::image_processor

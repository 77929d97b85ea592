#pragma once
// image_processor: the vision stage of the robot's chain, camera → vision/features.
//
// In simulation the camera boundary (image_server --sim) already delivers features
// (camera/sim_features), so this stage validates them, applies the confidence threshold and
// republishes them as vision/features: the process keeps its place in the chain, so the
// environment model reads the same topic in simulation and on the robot. The OpenCV pipeline
// on camera/image (colour classes, ball blob, obstacles, line points, pixel → metre
// calibration; DESIGN §2) is a later issue and will be a second input of this class.
//
// Per frame:
// - a frame of another robot, or one that fails vision::checkFeatures (non-finite position,
//   confidence outside [0, 1], bad width, negative stamp), is invalid: dropped and counted
//   (frame::kInvalidMessages);
// - a frame whose stamp is not newer than the last one passed on is stale (a duplicate or a
//   reordered frame; the newest frame supersedes it): dropped and counted
//   (frame::kDroppedMessages);
// - otherwise every ball, obstacle and line point whose confidence is below min_confidence is
//   removed (the default 0 keeps all) and the frame goes out with its stamp and seq unchanged.

#include <cstdint>
#include <optional>
#include <string>

#include "frame/health_stats.hpp"
#include "msg/vision_features.h"

namespace omni::image_processor {

struct ImageProcessorParams {
  int robot = 1;                ///< own robot number, 1..8
  double min_confidence = 0.0;  ///< candidates below it are dropped, in [0, 1]
};

/// What step() made of one frame.
struct ImageProcessorResult {
  std::optional<msg::VisionFeatures> features;  ///< to publish as vision/features
  std::optional<std::string> rejected;          ///< why the frame was dropped (for the log)
};

class ImageProcessor {
 public:
  /// Counts into `health`, which must outlive the processor. Throws std::invalid_argument for
  /// a robot outside 1..8 or a threshold outside [0, 1].
  ImageProcessor(const ImageProcessorParams& params, frame::HealthStats& health);

  ImageProcessorResult step(const msg::VisionFeatures& frame);

 private:
  ImageProcessorParams params_;
  frame::HealthStats& health_;
  std::optional<std::int64_t> last_stamp_;
};

}  // namespace omni::image_processor

#pragma once
// Validation of vision/features (and camera/sim_features) samples, shared by the processes that
// take them in: image_server (what the simulator sends), image_processor and environment_model.
// A sample is usable only as a whole: one bad candidate means the producer is broken, so the
// caller drops the sample and counts it as invalid.

#include <optional>
#include <string>

#include "msg/vision_features.h"

namespace omni::vision {

/// Why `features` is unusable, or nullopt when it is fine: a negative stamp; a candidate with
/// a non-finite position; a confidence outside [0, 1] (NaN included); an obstacle width that is
/// negative or not finite. The robot number is not checked here (the callers know their own).
std::optional<std::string> checkFeatures(const msg::VisionFeatures& features);

}  // namespace omni::vision

#include "image_processor/image_processor.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "image_processor/feature_checks.hpp"

namespace omni::image_processor {
namespace {

template <class Candidate>
void dropBelow(std::vector<Candidate>& candidates, double threshold) {
  std::erase_if(candidates, [threshold](const Candidate& c) { return c.confidence() < threshold; });
}

}  // namespace

ImageProcessor::ImageProcessor(const ImageProcessorParams& params, frame::HealthStats& health)
    : params_(params), health_(health) {
  if (params.robot < 1 || params.robot > 8) {
    throw std::invalid_argument("ImageProcessor: robot must be in 1..8");
  }
  if (!(params.min_confidence >= 0.0 && params.min_confidence <= 1.0)) {
    throw std::invalid_argument("ImageProcessor: min_confidence must be in [0, 1]");
  }
}

ImageProcessorResult ImageProcessor::step(const msg::VisionFeatures& frame) {
  ImageProcessorResult result;
  if (frame.robot() != params_.robot) {
    health_.count(frame::kInvalidMessages);
    result.rejected = "features of robot " + std::to_string(frame.robot()) + ", expected " +
                      std::to_string(params_.robot);
    return result;
  }
  if (const auto problem = vision::checkFeatures(frame)) {
    health_.count(frame::kInvalidMessages);
    result.rejected = "invalid features: " + *problem;
    return result;
  }
  if (last_stamp_ && frame.stamp_ns() <= *last_stamp_) {
    health_.count(frame::kDroppedMessages);
    result.rejected = "stale features stamped " + std::to_string(frame.stamp_ns()) +
                      " ns, last was " + std::to_string(*last_stamp_) + " ns";
    return result;
  }
  last_stamp_ = frame.stamp_ns();
  msg::VisionFeatures out = frame;
  dropBelow(out.balls(), params_.min_confidence);
  dropBelow(out.obstacles(), params_.min_confidence);
  dropBelow(out.line_points(), params_.min_confidence);
  result.features = std::move(out);
  return result;
}

}  // namespace omni::image_processor

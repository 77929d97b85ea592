#include "image_processor/feature_checks.hpp"

#include <cmath>
#include <cstddef>
#include <string_view>

namespace omni::vision {
namespace {

bool finite(const msg::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool unitInterval(double c) { return c >= 0.0 && c <= 1.0; }  // false for NaN

std::string where(std::string_view kind, std::size_t i, std::string_view problem) {
  return std::string(kind) + " " + std::to_string(i) + ": " + std::string(problem);
}

}  // namespace

std::optional<std::string> checkFeatures(const msg::VisionFeatures& features) {
  if (features.stamp_ns() < 0) {
    return "negative stamp " + std::to_string(features.stamp_ns());
  }
  for (std::size_t i = 0; i < features.balls().size(); ++i) {
    const msg::BallCandidate& b = features.balls()[i];
    if (!finite(b.position())) return where("ball", i, "position not finite");
    if (!unitInterval(b.confidence())) return where("ball", i, "confidence outside [0, 1]");
  }
  for (std::size_t i = 0; i < features.obstacles().size(); ++i) {
    const msg::ObstacleCandidate& o = features.obstacles()[i];
    if (!finite(o.position())) return where("obstacle", i, "position not finite");
    if (!(std::isfinite(o.width()) && o.width() >= 0.0)) {
      return where("obstacle", i, "width negative or not finite");
    }
    if (!unitInterval(o.confidence())) return where("obstacle", i, "confidence outside [0, 1]");
  }
  for (std::size_t i = 0; i < features.line_points().size(); ++i) {
    const msg::LinePoint& p = features.line_points()[i];
    if (!finite(p.position())) return where("line point", i, "position not finite");
    if (!unitInterval(p.confidence())) return where("line point", i, "confidence outside [0, 1]");
  }
  return std::nullopt;
}

}  // namespace omni::vision

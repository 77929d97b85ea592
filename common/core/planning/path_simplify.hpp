#pragma once
// Thinning a planned cell path into fewer waypoints. The smoothing of ch. 7.5.4 (m-point
// tangent average, curvature from the tangent change) belongs to core/paths and works on the
// raw cell path; this is for users that want a short polyline instead.

#include <vector>

#include "core/planning/forbidden_zone.hpp"

namespace omni::core {

/// Greedy line-of-sight thinning: from each kept waypoint, skip ahead to the farthest
/// following waypoint of an unbroken run whose direct segments stay clear of `zone`, keep it,
/// and go on from there. Keeps the first and last point; the result is a subsequence of
/// `path`, and every new segment is clear (a segment of the input that was not clear is kept
/// as it is, never made longer). Inputs of fewer than three points come back unchanged.
std::vector<Vec2> simplifyPath(const std::vector<Vec2>& path, const ForbiddenZone& zone);

}  // namespace omni::core

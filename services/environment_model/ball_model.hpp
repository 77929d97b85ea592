#pragma once
// The ball in the world frame: core's BallTracker (H∞ by default, Kalman selectable; two
// per-axis constant-velocity filters, thesis ch. 6) fed with the best ball candidate of each
// camera frame, plus the bookkeeping of a track: gating, confidence and expiry.
//
// - Measurement time is the frame's stamp. Before an update the tracker is predicted by the
//   stamp difference to the previous measurement; a frame older than the previous measurement
//   is out of order and not used (kStale).
// - Candidate choice: the highest confidence among the frame's candidates; once a track exists,
//   only among those within `gate` [m] of the track's prediction for the frame's stamp, or
//   within `gate` of the previous accepted candidate, so a false positive elsewhere cannot pull
//   an established track away. The second test keeps the real ball when the prediction is off
//   while the measurements are consistent (a filter transient: the thesis' H∞ parameters near
//   the existence boundary can throw the estimate off by a metre in one update, from which the
//   filter recovers with the next measurements). A frame whose candidates all lie outside the
//   gate does not update (kGatedOut). The first candidate after the start
//   or after an expiry starts a new track (the tracker sets the position, zero velocity).
// - Re-acquisition: after `reacquire_frames` consecutive frames whose candidates were all
//   gated out, the track is restarted on the best of them (kRestarted). The gate would
//   otherwise lock out the real ball for a whole timeout when it reappears elsewhere (placed
//   by the referee, or seen again after an occlusion). Frames without candidates do not count
//   either way.
// - Confidence: the chosen candidate's confidence at the measurement, decaying linearly with
//   the time since then, c(t) = c_m (1 − age / timeout); at age ≥ timeout the ball is invalid,
//   and the next candidate starts a new track without gating.
// - Estimate at time t: the constant-velocity prediction p + v (t − t_m) of the filter state;
//   the filter itself only moves on with measurements, so a frame that arrives after a world
//   model with a later stamp was published is still used at its own time.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/filters/ball_tracker.hpp"
#include "core/geometry/pose2.hpp"
#include "msg/world_model.h"

namespace omni::environment_model {

struct BallModelParams {
  core::BallTrackerConfig tracker{};
  double timeout_s = 1.0;    ///< a ball not measured for this long is invalid, > 0
  double gate_m = 1.0;       ///< gate around the prediction of an established track, > 0
  int reacquire_frames = 5;  ///< consecutive gated-out frames that restart the track, >= 1
};

/// A ball candidate already in the world frame.
struct WorldBallCandidate {
  core::Vec2 position;
  double confidence;
};

enum class BallUpdate {
  kUpdated,      ///< a candidate corrected the track (or started one)
  kNoCandidate,  ///< the frame had no ball
  kGatedOut,     ///< every candidate was outside the gate of the established track
  kRestarted,    ///< gated out for reacquire_frames frames in a row: a new track started
  kStale,        ///< the frame is older than the previous measurement
};

class BallModel {
 public:
  /// Throws std::invalid_argument for a timeout or gate that is not finite and > 0, fewer than
  /// one re-acquisition frame, or invalid filter parameters.
  explicit BallModel(const BallModelParams& params);

  /// One camera frame's candidates, measured at stamp_ns.
  BallUpdate measure(const std::vector<WorldBallCandidate>& candidates, std::int64_t stamp_ns);
  /// The estimate for time t_ns (not earlier than the latest measurement, else that time).
  msg::BallEstimate estimate(std::int64_t t_ns) const;
  /// H∞ existence-condition violations of both axes' filters since the start (0 for Kalman).
  std::size_t conditionViolations() const;

 private:
  bool tracking(std::int64_t t_ns) const;
  core::Vec2 predictedPosition(std::int64_t t_ns) const;

  BallModelParams params_;
  core::BallTracker tracker_;
  std::optional<std::int64_t> last_measurement_ns_;
  double last_confidence_ = 0.0;
  core::Vec2 last_measured_ = core::Vec2::Zero();  ///< the previous accepted candidate
  int gated_frames_ = 0;
};

}  // namespace omni::environment_model

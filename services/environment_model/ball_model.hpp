#pragma once
// The ball in the world frame: core's BallTracker (H∞ by default, Kalman selectable; two
// per-axis constant-velocity filters, thesis ch. 6) fed with the best ball candidate of each
// camera frame, plus the bookkeeping of a track: gating, confidence, expiry and guards against
// a diverging filter.
//
// - Measurement time is the frame's stamp. Before an update the tracker is predicted by the
//   stamp difference to the previous measurement (at most the timeout, as a track older than
//   that has expired); a frame older than the previous measurement is out of order and not used
//   (kStale).
// - Plausible candidates only: a candidate farther than bounds_margin outside the area within
//   the walls (|x| ≤ bounds.x, |y| ≤ bounds.y) cannot be the ball (a false positive, or a
//   detection put there by a wrong pose) and is ignored, as is one that is not finite.
// - Candidate choice: the highest confidence among the frame's candidates; once a track exists,
//   only among those within `gate` [m] of the track's prediction for the frame's stamp, or
//   within `gate` of the previous accepted candidate, so a false positive elsewhere cannot pull
//   an established track away. The second test keeps the real ball when the prediction is off
//   while the measurements are consistent (a filter transient: the thesis' H∞ parameters near
//   the existence boundary can throw the estimate off by a metre in one update, from which the
//   filter recovers with the next measurements; a restart would begin that transient anew). A
//   frame whose candidates all lie outside the gate does not update (kGatedOut). The first
//   candidate after the start or after an expiry starts a new track (the tracker sets the
//   position, zero velocity).
// - Re-acquisition: after `reacquire_frames` consecutive gated-out frames whose candidates are
//   consistent with each other (each within gate + max_speed · Δt of the one of the frame
//   before), the track is restarted on them (kRestarted): the tracker is reset and fed the
//   pending candidates in order, so the new track has seen their motion (how much velocity it
//   picks up from a few frames depends on the filter's P0; the thesis' values trust the zero
//   start velocity, and a sequence that makes no sane track starts at its latest candidate
//   alone). This handles the
//   real ball reappearing elsewhere (placed by the referee, seen again after an occlusion) and a
//   ball whose motion the filter no longer follows (a kick, a bounce, a filter that has run
//   off). Frames without candidates do not count either way; an inconsistent frame starts the
//   pending sequence anew; a gated-in frame clears it.
// - Divergence guard, after every update: the filter has diverged when its state or P is not
//   finite, an entry of P exceeds kMaxCovariance, its speed exceeds kDivergenceFactor ·
//   max_speed, or the correction moved its position away from the candidate it used, to more
//   than `gate` from it (a correction with a position gain K in [0, 2] brings the estimate
//   closer, |1 − K| ≤ 1; the thesis' H∞ parameters near the existence boundary reach K ≈ 4
//   to 10 at 20 ms, after gaps in the detections or a jump, and the error then grows threefold
//   and more per frame, to thousands of metres and beyond), or its position lies farther than
//   bounds_margin outside the bounds. A diverged track is reset at that candidate (kReset). A
//   lagging filter (a kick the slow x-axis filter follows only within seconds) is not diverged:
//   its corrections still approach the candidates.
// - Confidence: the chosen candidate's confidence at the measurement, decaying linearly with
//   the time since then, c(t) = c_m (1 − age / timeout); at age ≥ timeout the ball is invalid,
//   and the next candidate starts a new track without gating.
// - Estimate at time t: the constant-velocity prediction p + v (t − t_m) of the filter state,
//   with v limited to max_speed and p to the bounds (a velocity component pointing out of a
//   bound the position was held at is dropped); a non-finite state is never published (the
//   ball is invalid then). The filter itself only moves on with measurements, so a frame that
//   arrives after a world model with a later stamp was published is still used at its own
//   time.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/filters/ball_tracker.hpp"
#include "core/geometry/pose2.hpp"
#include "msg/world_model.h"

namespace omni::environment_model {

/// An entry of a filter's P beyond this means the filter has blown up (steady state is below 1,
/// P0 of the thesis' H∞ filter 30; the H∞ game solution near its existence boundary reaches
/// thousands).
inline constexpr double kMaxCovariance = 1e6;
/// A filter faster than this multiple of max_speed has diverged.
inline constexpr double kDivergenceFactor = 1.5;

struct BallModelParams {
  core::BallTrackerConfig tracker{};
  double timeout_s = 1.0;    ///< a ball not measured for this long is invalid, > 0
  double gate_m = 1.0;       ///< gate around the prediction of an established track, > 0
  int reacquire_frames = 5;  ///< consecutive consistent gated-out frames that restart, >= 1
  /// Half extents of the area within the walls [m] (MSL: 18 × 12 m, walls 1 m out), > 0.
  core::Vec2 bounds{10.0, 7.0};
  double bounds_margin_m = 1.0;  ///< candidates farther outside the bounds are ignored, >= 0
  double max_speed = 12.0;       ///< the published speed limit [m/s] (kicks reach 10), > 0
};

/// A ball candidate already in the world frame.
struct WorldBallCandidate {
  core::Vec2 position;
  double confidence;
};

enum class BallUpdate {
  kUpdated,      ///< a candidate corrected the track (or started one)
  kNoCandidate,  ///< the frame had no (plausible) ball
  kGatedOut,     ///< every candidate was outside the gate of the established track
  kRestarted,    ///< gated out consistently for reacquire_frames frames: a new track started
  kReset,        ///< the filter diverged with this update: a new track started at the candidate
  kStale,        ///< the frame is older than the previous measurement
};

class BallModel {
 public:
  /// Throws std::invalid_argument for a timeout, gate, bound or speed that is not finite and
  /// > 0 (the margin >= 0), fewer than one re-acquisition frame, or invalid filter parameters.
  explicit BallModel(const BallModelParams& params);

  /// One camera frame's candidates, measured at stamp_ns.
  BallUpdate measure(const std::vector<WorldBallCandidate>& candidates, std::int64_t stamp_ns);
  /// The estimate for time t_ns (not earlier than the latest measurement, else that time):
  /// always finite, within the bounds and at most max_speed.
  msg::BallEstimate estimate(std::int64_t t_ns) const;
  /// H∞ existence-condition violations of both axes' filters since the start (0 for Kalman).
  std::size_t conditionViolations() const;

 private:
  struct Stamped {
    core::Vec2 position;
    double confidence;
    std::int64_t stamp_ns;
  };

  bool tracking(std::int64_t t_ns) const;
  bool plausible(const WorldBallCandidate& c) const;
  /// The tracker after a correction from `prior` with the candidate at `used`.
  bool healthy(const core::Vec2& prior, const core::Vec2& used) const;
  core::Vec2 predictedPosition(std::int64_t t_ns) const;
  /// Appends the best gated-out candidate to the pending sequence (or starts it anew).
  void addPending(const std::vector<const WorldBallCandidate*>& outside, std::int64_t stamp_ns);
  /// A new track fed with `sequence` in order (the last one is the measurement).
  void startTrack(const std::vector<Stamped>& sequence);
  void accept(const Stamped& m);

  BallModelParams params_;
  core::BallTracker tracker_;
  std::optional<std::int64_t> last_measurement_ns_;
  double last_confidence_ = 0.0;
  core::Vec2 last_measured_ = core::Vec2::Zero();  ///< the previous accepted candidate
  std::vector<Stamped> pending_;  ///< consistent gated-out candidates, oldest first
};

}  // namespace omni::environment_model

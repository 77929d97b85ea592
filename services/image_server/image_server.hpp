#pragma once
// image_server: the robot's camera boundary. On the robot it will deliver camera/image from the
// camera (V4L, a later issue); in simulation (source `sim`, the only source for now) a camera
// frame is a simulator tick: the simulator publishes every robot's features (sim/sensing) and
// the tick (sim/tick) on the field domain, and this class turns them into the robot domain's
// camera/sim_features and sim/tick.
//
// What it relays:
// - sim/sensing samples of other robots are not this robot's camera: ignored, not counted.
// - Own samples are validated (vision::checkFeatures: finite positions, confidences in [0, 1],
//   widths >= 0); a bad one is dropped and counted invalid.
// - The features go out with robot = own number, stamp = the tick's sim_time_ns (realtime: the
//   camera clock's time at relay, ImageServerParams::camera_clock) and seq = the tick number
//   (mod 2^32): in simulation the tick is the exposure time of the frame. The
//   sample's own robot and stamp fields are not used (the instance key names the robot).
//
// Order, for lockstep: a tick and the features of the same tick go out together, the features
// FIRST, then the tick. The features start the chain image_processor → environment_model →
// tactics → robot/drive; robot_server watches sim/tick and stops the robot when no valid drive
// command came for 100 ms of simulated time. Publishing the tick last gives the chain its
// head start, so robot_server's deadline check sees tick k only after tactics had its chance to
// answer the features of tick k; a tick first would let robot_server run its check against a
// tick whose frame the chain has not even received yet.
//
// The two field-domain topics arrive on different readers, so their order is not guaranteed;
// the class pairs them by tick number:
// - a tick whose features are not here yet is held until they arrive;
// - a held tick goes out without features (counted as "ticks_without_features") as soon as it
//   is clear that its features will not come: a newer tick or newer features arrived;
// - features older than the last relayed tick are stale: dropped and counted as dropped; so
//   are features replaced by newer ones before their tick came;
// - a tick not newer than the last relayed one (a repeat, e.g. transient-local history after a
//   reconnect) is dropped and counted as dropped; a newer tick whose sim time goes back is
//   invalid.
// The sim/sensing sample carries only a tick number; the service's clock observes the tick's
// sim_time_ns.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "frame/health_stats.hpp"
#include "msg/sim.h"
#include "msg/sim_tick.h"
#include "msg/vision_features.h"

namespace omni::image_server {

/// Counted for every tick relayed without its robot's features.
inline constexpr std::string_view kTicksWithoutFeatures = "ticks_without_features";

struct ImageServerParams {
  int team = 0;   ///< own team slot, 0 or 1
  int robot = 1;  ///< own robot number, 1..8
  /// Realtime: the camera's clock, read when a frame is relayed, stamps its features (as a
  /// camera driver stamps a frame at capture), so that they share the robot's time with the
  /// odometry; the simulator's tick time would lie in another time base. Empty in lockstep,
  /// where the tick's sim_time_ns is the robot's time.
  std::function<std::int64_t()> camera_clock;
};

/// One relayed frame: publish `features` (if any) on camera/sim_features, then `tick` on
/// sim/tick.
struct RelayedFrame {
  std::optional<msg::VisionFeatures> features;
  msg::SimTick tick;
};

/// What one input led to: frames to publish, oldest first, and why the input was dropped.
struct ImageServerResult {
  std::vector<RelayedFrame> frames;
  std::optional<std::string> rejected;
};

class ImageServer {
 public:
  /// Counts into `health`, which must outlive the server. Throws std::invalid_argument for a
  /// team outside 0..1 or a robot outside 1..8.
  ImageServer(const ImageServerParams& params, frame::HealthStats& health);

  /// A sim/sensing sample (any robot's).
  ImageServerResult onSensing(const msg::SimSensing& sensing);
  /// A sim/tick sample.
  ImageServerResult onTick(const msg::SimTick& tick);

 private:
  struct HeldFeatures {
    std::uint64_t tick;
    msg::VisionFeatures features;
  };
  RelayedFrame relay(const msg::SimTick& tick, std::optional<HeldFeatures> features);
  RelayedFrame relayWithoutFeatures(const msg::SimTick& tick);

  ImageServerParams params_;
  frame::HealthStats& health_;
  std::optional<std::uint64_t> last_tick_;
  std::optional<std::int64_t> last_time_ns_;
  std::optional<HeldFeatures> features_;   ///< own features whose tick has not come yet
  std::optional<msg::SimTick> held_tick_;  ///< a tick waiting for its features
};

}  // namespace omni::image_server

#pragma once
// Deterministic, fully populated samples of every message type, and their CDR bytes, for the
// round-trip tests: a sample that went through DDS and back must serialize to the same bytes.

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <random>
#include <vector>

#include "msg/camera_image.h"
#include "msg/drive_command.h"
#include "msg/health.h"
#include "msg/match.h"
#include "msg/odometry.h"
#include "msg/referee.h"
#include "msg/robot_status.h"
#include "msg/sim.h"
#include "msg/sim_tick.h"
#include "msg/team_mate.h"
#include "msg/vision_features.h"
#include "msg/world_model.h"

namespace omni::test {

/// The values a sample is filled with; every field gets a value that differs from its default.
class SampleRng {
 public:
  explicit SampleRng(std::uint64_t seed) : engine_(seed) {}
  double real(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  /// In [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(engine_);
  }
  std::uint64_t bits() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

void fill(msg::CameraImage& m, SampleRng& rng);
void fill(msg::VisionFeatures& m, SampleRng& rng);
void fill(msg::Odometry& m, SampleRng& rng);
void fill(msg::RobotStatus& m, SampleRng& rng);
void fill(msg::DriveCommand& m, SampleRng& rng);
void fill(msg::WorldModel& m, SampleRng& rng);
void fill(msg::TeamIntent& m, SampleRng& rng);
void fill(msg::TeamMateState& m, SampleRng& rng);
void fill(msg::RefereeState& m, SampleRng& rng);
void fill(msg::SimTick& m, SampleRng& rng);
void fill(msg::Health& m, SampleRng& rng);
void fill(msg::SimSensing& m, SampleRng& rng);
void fill(msg::SimBoard& m, SampleRng& rng);
void fill(msg::SimTruth& m, SampleRng& rng);
void fill(msg::ArbiterCall& m, SampleRng& rng);
void fill(msg::SimControl& m, SampleRng& rng);
void fill(msg::MatchReport& m, SampleRng& rng);

/// A sample of T whose every field is set from `seed`.
template <class T>
T makeSample(std::uint64_t seed) {
  T sample;
  SampleRng rng(seed);
  fill(sample, rng);
  return sample;
}

/// The CDR serialization of `sample` as PubSubT produces it on the wire.
template <class PubSubT, class T>
std::vector<std::uint8_t> cdrBytes(const T& sample) {
  PubSubT type;
  auto* data = const_cast<T*>(&sample);  // the Fast DDS API is not const-correct; nothing changes
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) {
    return {};
  }
  return {payload.data, payload.data + payload.length};
}

}  // namespace omni::test

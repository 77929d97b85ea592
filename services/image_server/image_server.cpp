#include "image_server/image_server.hpp"

#include <stdexcept>
#include <utility>

#include "image_processor/feature_checks.hpp"

namespace omni::image_server {

ImageServer::ImageServer(const ImageServerParams& params, frame::HealthStats& health)
    : params_(params), health_(health) {
  if (params.team < 0 || params.team > 1) {
    throw std::invalid_argument("ImageServer: team must be 0 or 1");
  }
  if (params.robot < 1 || params.robot > 8) {
    throw std::invalid_argument("ImageServer: robot must be in 1..8");
  }
}

RelayedFrame ImageServer::relay(const msg::SimTick& tick, std::optional<HeldFeatures> held) {
  RelayedFrame frame;
  frame.tick = tick;
  if (held) {
    msg::VisionFeatures features = std::move(held->features);
    features.robot(static_cast<std::uint8_t>(params_.robot));
    features.stamp_ns(params_.camera_clock ? params_.camera_clock() : tick.sim_time_ns());
    features.seq(static_cast<std::uint32_t>(tick.tick()));
    frame.features = std::move(features);
  }
  last_tick_ = tick.tick();
  last_time_ns_ = tick.sim_time_ns();
  return frame;
}

RelayedFrame ImageServer::relayWithoutFeatures(const msg::SimTick& tick) {
  health_.count(kTicksWithoutFeatures);
  return relay(tick, std::nullopt);
}

ImageServerResult ImageServer::onSensing(const msg::SimSensing& sensing) {
  ImageServerResult result;
  if (sensing.team() != params_.team || sensing.robot() != params_.robot) return result;
  if (const auto problem = vision::checkFeatures(sensing.features())) {
    health_.count(frame::kInvalidMessages);
    result.rejected =
        "invalid sim/sensing for tick " + std::to_string(sensing.tick()) + ": " + *problem;
    return result;
  }
  const std::uint64_t tick = sensing.tick();
  if ((last_tick_ && tick <= *last_tick_) || (held_tick_ && tick < held_tick_->tick()) ||
      (features_ && tick <= features_->tick)) {
    health_.count(frame::kDroppedMessages);
    result.rejected = "stale sim/sensing for tick " + std::to_string(tick);
    return result;
  }
  if (features_) {
    // Newer features replace ones whose tick never came.
    health_.count(frame::kDroppedMessages);
    result.rejected = "sim/sensing for tick " + std::to_string(features_->tick) +
                      " replaced before its tick arrived";
  }
  features_ = HeldFeatures{tick, sensing.features()};
  if (held_tick_) {
    if (held_tick_->tick() == tick) {
      result.frames.push_back(relay(*held_tick_, std::exchange(features_, std::nullopt)));
      held_tick_.reset();
    } else if (held_tick_->tick() < tick) {
      // The held tick's features will not come any more: newer ones are here.
      result.frames.push_back(relayWithoutFeatures(*held_tick_));
      held_tick_.reset();
    }
  }
  return result;
}

ImageServerResult ImageServer::onTick(const msg::SimTick& tick) {
  ImageServerResult result;
  const std::uint64_t newest = held_tick_ ? held_tick_->tick() : last_tick_.value_or(0);
  if ((held_tick_ || last_tick_) && tick.tick() <= newest) {
    health_.count(frame::kDroppedMessages);
    result.rejected = "repeated sim/tick " + std::to_string(tick.tick());
    return result;
  }
  const std::int64_t latest_time =
      held_tick_ ? held_tick_->sim_time_ns() : last_time_ns_.value_or(0);
  if (tick.sim_time_ns() < 0 ||
      ((held_tick_ || last_time_ns_) && tick.sim_time_ns() < latest_time)) {
    health_.count(frame::kInvalidMessages);
    result.rejected = "sim/tick " + std::to_string(tick.tick()) + " with sim time " +
                      std::to_string(tick.sim_time_ns()) + " ns going back";
    return result;
  }
  if (held_tick_) {
    // Its features did not come before the next tick: relay it alone, in order.
    result.frames.push_back(relayWithoutFeatures(*held_tick_));
    held_tick_.reset();
  }
  if (features_ && features_->tick == tick.tick()) {
    result.frames.push_back(relay(tick, std::exchange(features_, std::nullopt)));
  } else if (features_ && features_->tick > tick.tick()) {
    result.frames.push_back(relayWithoutFeatures(tick));
  } else {
    if (features_) {
      health_.count(frame::kDroppedMessages);
      result.rejected =
          "sim/sensing for tick " + std::to_string(features_->tick) + " never got its tick";
      features_.reset();
    }
    held_tick_ = tick;
  }
  return result;
}

}  // namespace omni::image_server

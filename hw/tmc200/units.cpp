#include "tmc200/units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tmc200/codec.hpp"

namespace omni::hw::tmc200 {
namespace {

void requireRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(std::string("WheelUnits: ") + name + " must be in [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                std::to_string(value));
  }
}

}  // namespace

WheelUnits::WheelUnits(double rpm, double gear, double diameter, int impulses)
    : max_motor_rpm(rpm), gear_ratio(gear), wheel_diameter_m(diameter), encoder_impulses(impulses) {
  requireRange("max_motor_rpm", rpm, 100.0, 60000.0);
  requireRange("gear_ratio", gear, 1.0, 1000.0);
  requireRange("wheel_diameter_m", diameter, 0.01, 1.0);
  requireRange("encoder_impulses", impulses, 1.0, 32767.0);
}

WheelUnits WheelUnits::attempto() { return WheelUnits(8200.0, 18.0, 0.080, 500); }

double WheelUnits::maxWheelSpeed() const {
  return max_motor_rpm / 60.0 / gear_ratio * std::numbers::pi * wheel_diameter_m;
}

int WheelUnits::toUnits(double wheel_speed_mps) const {
  if (std::isnan(wheel_speed_mps)) return 0;
  const double units = wheel_speed_mps / maxWheelSpeed() * kSpeedFullScale;
  const double clipped = std::clamp(units, -double(kSpeedFullScale), double(kSpeedFullScale));
  return static_cast<int>(std::lround(clipped));
}

double WheelUnits::toMetresPerSecond(int units) const {
  return static_cast<double>(units) / kSpeedFullScale * maxWheelSpeed();
}

double WheelUnits::distancePerStep() const {
  return std::numbers::pi * wheel_diameter_m / gear_ratio / sencoPulses();
}

int WheelUnits::sencoDistance() const {
  return static_cast<int>(std::lround(distancePerStep() * 1e6));
}

double currentToAmpere(int raw, double full_scale_a) {
  return static_cast<double>(raw) / kSpeedFullScale * full_scale_a;
}

int currentLimitRaw(double milliampere) {
  if (!std::isfinite(milliampere)) return 0;
  const double raw = milliampere / 10000.0 * kSpeedFullScale;
  return static_cast<int>(std::lround(std::clamp(raw, 0.0, double(kSpeedFullScale))));
}

double supplyTicksToVolt(int ticks, double ticks_per_volt, double offset_v) {
  return static_cast<double>(ticks) / ticks_per_volt + offset_v;
}

int voltToSupplyTicks(double volt, double ticks_per_volt, double offset_v) {
  if (!std::isfinite(volt)) return 0;
  return static_cast<int>(std::lround(std::max(0.0, (volt - offset_v) * ticks_per_volt)));
}

}  // namespace omni::hw::tmc200

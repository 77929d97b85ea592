#pragma once
// Conversions between the board's integer units and SI (TMC200.md, thesis ch. 2.1).
//
// A speed of ±1024 is the motor's maximum rpm as set with SENCO. With the Attempto drive
// (Maxon RE 30 at 8200 rpm, 18:1 gear, 80 mm wheels) that is 8200/60/18 · π · 0.08 m =
// 1.908 m/s at the wheel, the thesis' "1.9 m/s".

#include <cstdint>

namespace omni::hw::tmc200 {

/// One drive train: motor, gear, wheel and encoder. The constructor validates every field.
struct WheelUnits {
  double max_motor_rpm;     ///< motor speed of ±1024 units (SENCO rpm) [1/min]
  double gear_ratio;        ///< motor revolutions per wheel revolution
  double wheel_diameter_m;  ///< [m]
  int encoder_impulses;     ///< impulses per motor revolution (SENCO gets twice this)

  /// Throws std::invalid_argument unless 100 ≤ rpm ≤ 60000, 1 ≤ gear ≤ 1000,
  /// 0.01 m ≤ diameter ≤ 1 m and 1 ≤ impulses ≤ 32767 (the bounds catch unit mistakes).
  WheelUnits(double max_motor_rpm, double gear_ratio, double wheel_diameter_m, int encoder_impulses);

  /// The Attempto robots' drive: 8200 rpm, 18:1, 80 mm, 500 impulses.
  static WheelUnits attempto();

  /// Wheel speed of 1024 units [m/s] (1.908 m/s for attempto()).
  double maxWheelSpeed() const;
  /// Wheel speed [m/s] → units, rounded to the nearest integer and clipped to ±1024. NaN → 0.
  int toUnits(double wheel_speed_mps) const;
  /// Units → wheel speed [m/s] (no clipping: the board may report slightly beyond ±1024).
  double toMetresPerSecond(int units) const;
  /// SENCO's first argument: 2 × impulses per motor revolution.
  int sencoPulses() const { return 2 * encoder_impulses; }
  /// Wheel travel per SENCO encoder step [m].
  double distancePerStep() const;
  /// SENCO's `dist`: distance per encoder step in micrometres, rounded (unit inferred).
  int sencoDistance() const;
};

/// Board current unit → ampere: 1024 = full scale (10 A or 5 A by board; 10 A default,
/// inferred).
double currentToAmpere(int raw, double full_scale_a);
/// SCLIM raw value of a current [mA]: raw = mA / 10000 · 1024, rounded, clipped to 0..1024.
int currentLimitRaw(double milliampere);
/// Supply ADC ticks → volt: ticks / ticks_per_volt + offset (≈ ticks/23 + 1.5 V, inferred).
double supplyTicksToVolt(int ticks, double ticks_per_volt, double offset_v);
/// Volt → supply ADC ticks (inverse of supplyTicksToVolt, rounded, clipped at 0).
int voltToSupplyTicks(double volt, double ticks_per_volt, double offset_v);

}  // namespace omni::hw::tmc200

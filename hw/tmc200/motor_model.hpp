#pragma once
// Physical models behind the TMC200 emulator: a DC motor with gear and wheel load, the board's
// PID velocity loop, the winding thermal model and the battery.
//
// Motor: a Maxon RE 30 (60 W, 24 V winding), datasheet-like values: torque constant
// k = 25.9 mNm/A (= back-EMF constant 25.9 mV·s/rad), terminal resistance R = 0.611 Ω, rotor
// inertia 33.5 g·cm², no-load speed ≈ 8800 rpm at 24 V, so about 8200 rpm under load as the
// thesis quotes. Inductance (0.12 mH, τ_e = 0.2 ms) is neglected at the 1 ms step. The load at
// the shaft is the rotor plus a third of a 20 kg robot through the 18:1 gear and 40 mm wheel
// radius, (20/3)·0.04²/18² = 3.3e-5 kg·m², plus gear and wheel: J = 3.7e-5 kg·m² in all,
// a mechanical time constant J·R/k² ≈ 34 ms. Viscous friction 1e-5 N·m·s (≈ 0.35 A no-load
// current at full speed). These are plausible, not identified: field_sim can replace the
// whole wheel with its own dynamics through the emulator's hook.

#include <array>

namespace omni::hw::tmc200 {

/// DC motor and reflected load, at the motor shaft.
struct MotorParameters {
  double torque_constant = 0.0259;   ///< k [N·m/A] = back-EMF constant [V·s/rad]
  double resistance = 0.611;         ///< R [Ω]
  double inertia = 3.7e-5;           ///< J [kg·m²] rotor + reflected load
  double viscous_friction = 1e-5;    ///< b [N·m·s]

  /// Throws std::invalid_argument unless every value is positive and finite (b ≥ 0).
  void validate() const;
};

/// A DC motor driven by a PWM power stage with an optional current limit.
class DcMotor {
 public:
  explicit DcMotor(MotorParameters params = {});

  /// One step of length dt [s]: duty in [−1, 1] of the supply voltage [V]; the power stage
  /// reduces the duty so |current| ≤ current_limit_a (≤ 0: no limit); load_torque [N·m] acts
  /// on the shaft (positive accelerates). Semi-implicit in the back-EMF and friction, so it is
  /// stable at any dt.
  void step(double duty, double supply_v, double current_limit_a, double load_torque, double dt);
  /// Coasting: power stage off (no current), friction and load only.
  void coast(double load_torque, double dt);
  /// Sets the speed (for a hook that owns the dynamics); current and duty as given.
  void impose(double omega, double current_a, double supply_v);

  double omega() const { return omega_; }       ///< shaft speed [rad/s]
  double current() const { return current_; }   ///< [A]
  double duty() const { return duty_; }         ///< effective duty [−1, 1]
  /// Power drawn from the supply [W] (0 when regenerating: the stage is taken as not
  /// recharging the battery).
  double supplyPower(double supply_v) const;
  const MotorParameters& parameters() const { return params_; }
  void stop() { omega_ = current_ = duty_ = 0.0; }

 private:
  MotorParameters params_;
  double omega_ = 0.0;
  double current_ = 0.0;
  double duty_ = 0.0;
};

/// The board's PID velocity loop in board units: error in speed units (±1024 = max rpm),
/// output in PWM units (±1024 = 100 %). The board's gain scaling is not public; this one
/// (*inferred*, emulator only) makes the documented gains 25/120/0 a well-damped loop on the
/// RE 30: output = kp/16·e + ki/4·∫e dt + kd/16·(de/dt)·1 ms, with the integral frozen while
/// the output saturates (anti-windup).
class VelocityPid {
 public:
  /// Output [PWM units] for error e [speed units] over dt [s].
  double step(double error, int kp, int ki, int kd, double dt);
  void reset() { integral_ = 0.0; previous_error_ = 0.0; first_ = true; }

 private:
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  bool first_ = true;
};

/// The board's winding temperature model, first order: dT/dt = (P·R_th − (T − T_a)) / τ.
/// STMCO's tw, ktn, ktz are read as T_a [°C], R_th [K/W] and τ [s] (*inferred*: the defaults
/// 27, 2, 16 match an RE 30's 1.7 K/W winding–housing resistance and 16 s winding time constant).
class WindingThermal {
 public:
  explicit WindingThermal(double initial_c = 27.0) : temperature_(initial_c) {}
  /// Advances by dt [s] with copper loss power_w [W].
  void step(double power_w, int tw, int ktn, int ktz, double dt);
  double temperature() const { return temperature_; }

 private:
  double temperature_;
};

/// Battery parameters: a 20-cell NiMH pack.
struct BatteryParameters {
  double capacity_ah = 3.0;
  double full_v = 25.5;            ///< open-circuit voltage full
  double empty_v = 21.5;           ///< open-circuit voltage empty
  double internal_resistance = 0.15;  ///< [Ω]
  double idle_current_a = 0.3;     ///< board and logic
  double initial_charge = 1.0;     ///< state of charge 0..1

  /// Throws std::invalid_argument unless capacity > 0, full > empty > 0, R ≥ 0, idle ≥ 0 and
  /// 0 ≤ charge ≤ 1.
  void validate() const;
};

/// A battery whose open-circuit voltage falls linearly with the charge drawn, behind an internal
/// resistance.
class Battery {
 public:
  explicit Battery(BatteryParameters params = {});
  /// Draws current_a [A] (plus the idle current) for dt [s].
  void draw(double current_a, double dt);
  /// Terminal voltage at the last drawn current.
  double voltage() const;
  double charge() const { return charge_; }
  const BatteryParameters& parameters() const { return params_; }

 private:
  BatteryParameters params_;
  double charge_;
  double last_current_ = 0.0;
};

}  // namespace omni::hw::tmc200

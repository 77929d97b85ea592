// The TMC200 board model without a pty: protocol behaviour, the motor loop, battery, thermal
// protection, watchdog, reset, kicker outputs, faults and the wheel hook.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tmc200/codec.hpp"
#include "tmc200/emulator.hpp"

namespace omni::hw::tmc200 {
namespace {

using namespace std::chrono_literals;

std::string ask(Tmc200Emulator& e, const std::string& line) {
  e.receive(line + "\n");
  return e.takeOutput();
}

FeedbackAnswer feedbackOf(const std::string& answer) {
  ParseResult<Answer> r = parseAnswer(answer);
  if (!std::holds_alternative<Answer>(r) || !std::holds_alternative<FeedbackAnswer>(std::get<Answer>(r))) {
    ADD_FAILURE() << "not a feedback line: '" << answer << "'";
    return {};
  }
  return std::get<FeedbackAnswer>(std::get<Answer>(r));
}

void configure(Tmc200Emulator& e, int level = 5) {
  std::vector<std::string> lines = {"SMODE 2", "SSEND " + std::to_string(level)};
  for (int m = 1; m <= 3; ++m) {
    const std::string mi = " M" + std::to_string(m);
    lines.push_back("SENCO" + mi + " 1000 8200 14");
    lines.push_back("SVREG" + mi + " 25 120 0");
    lines.push_back("SCLIM" + mi + " 717 358");
  }
  for (const auto& l : lines) ASSERT_EQ(ask(e, l), "OK\r\n") << l;
}

TEST(Tmc200Emulator, UnknownOrMalformedCommandsGetErr) {
  Tmc200Emulator e;
  EXPECT_EQ(ask(e, "HELLO"), "ERR\r\n");
  EXPECT_EQ(ask(e, "SV 1 2"), "ERR\r\n");
  EXPECT_EQ(ask(e, "SMODE 7"), "ERR\r\n") << "only modes 0..2 exist";
  EXPECT_EQ(e.counters().err_answers, 3u);
}

TEST(Tmc200Emulator, PowerOnStateAnswersSvWithOkAndCannotRunVelocityControl) {
  Tmc200Emulator e;
  EXPECT_EQ(ask(e, "GMODE"), "MODE 0\r\n");
  EXPECT_EQ(ask(e, "GENCO M1"), "ENCO M1 0 0 0\r\n");
  EXPECT_EQ(ask(e, "SMODE 2"), "OK\r\n");
  EXPECT_EQ(ask(e, "SV 500 500 500"), "OK\r\n");
  e.advance(500ms);
  EXPECT_FALSE(e.configured());
  for (double v : e.wheelSpeeds()) EXPECT_EQ(v, 0.0) << "no SENCO, no velocity control";
}

TEST(Tmc200Emulator, PidVelocityLoopReachesTheSetPoints) {
  Tmc200Emulator e;
  configure(e);
  ask(e, "SV 512 -512 100");
  e.advance(1500ms);
  const auto w = e.wheelSpeeds();
  const double full = WheelUnits::attempto().maxWheelSpeed();
  EXPECT_NEAR(w[0], full * 512 / 1024, 0.01 * full);
  EXPECT_NEAR(w[1], -full * 512 / 1024, 0.01 * full);
  EXPECT_NEAR(w[2], full * 100 / 1024, 0.01 * full);
  const FeedbackAnswer fb = feedbackOf(ask(e, "SV 512 -512 100"));
  ASSERT_TRUE(fb.velocity);
  EXPECT_NEAR((*fb.velocity)[0], 512, 10);
  EXPECT_NEAR((*fb.velocity)[1], -512, 10);
  // Current limit: the start of a full-speed step draws at most SCLIM's 7 A.
  Tmc200Emulator f;
  configure(f);
  ask(f, "SV 1024 1024 1024");
  double peak = 0.0;
  for (int i = 0; i < 200; ++i) {
    f.advance(1ms);
    peak = std::max(peak, std::abs(f.motors()[0].current_a));
  }
  EXPECT_LE(peak, 717.0 / 1024 * 10.0 + 1e-9);
  EXPECT_GT(peak, 6.0) << "a full step must hit the limit";
}

TEST(Tmc200Emulator, FeedbackGroupsFollowTheSendLevel) {
  for (int level = 0; level <= 5; ++level) {
    Tmc200Emulator e;
    configure(e, level);
    const std::string a = ask(e, "SV 10 10 10");
    if (level == 0) {
      EXPECT_EQ(a, "OK\r\n");
      continue;
    }
    const FeedbackAnswer fb = feedbackOf(a);
    EXPECT_EQ(fb.velocity.has_value(), level >= 1) << level;
    EXPECT_EQ(fb.current.has_value(), level >= 2) << level;
    EXPECT_EQ(fb.counter.has_value(), level >= 3) << level;
    EXPECT_EQ(fb.cycle_time.has_value(), level >= 3) << level;
    EXPECT_EQ(!fb.distance.empty(), level >= 4) << level;
    EXPECT_EQ(fb.pwm.has_value(), level >= 5) << level;
    EXPECT_EQ(fb.power_stage_errors.has_value(), level >= 5) << level;
    EXPECT_EQ(fb.supply_ticks.has_value(), level >= 5) << level;
    EXPECT_TRUE(fb.temperature && fb.cutout_flags) << "newer firmware: every cycle";
  }
}

TEST(Tmc200Emulator, CounterCycleTimeAndEncoderSteps) {
  Tmc200Emulator e;
  configure(e);
  ask(e, "SV 1024 0 0");
  e.advance(2s);
  int previous = feedbackOf(ask(e, "SV 1024 0 0")).counter.value_or(-1);
  long steps = 0;
  for (int i = 0; i < 300; ++i) {
    e.advance(20ms);
    const FeedbackAnswer fb = feedbackOf(ask(e, "SV 1024 0 0"));
    ASSERT_TRUE(fb.counter && fb.cycle_time);
    EXPECT_EQ(*fb.counter, (previous + 1) % 256);
    previous = *fb.counter;
    EXPECT_EQ(*fb.cycle_time, 20);
    steps += fb.distance.at(0);
  }
  // 6 s at the measured speed: steps = rpm/60 · 6 s · 1000 steps per revolution.
  const double rpm = e.motors()[0].speed_units / 1024.0 * 8200.0;
  EXPECT_NEAR(static_cast<double>(steps), rpm / 60.0 * 6.0 * 1000.0, 0.01 * rpm / 60.0 * 6.0 * 1000.0);
}

TEST(Tmc200Emulator, BatteryDrainsFasterAndSagsUnderLoad) {
  Tmc200Emulator idle, loaded;
  configure(idle);
  configure(loaded);
  for (int m = 0; m < 3; ++m) loaded.setExternalTorque(m, -0.1);
  ask(loaded, "SV 800 800 800");
  idle.advance(3s);
  loaded.advance(3s);
  EXPECT_LT(loaded.batteryCharge(), idle.batteryCharge());
  EXPECT_LT(loaded.batteryVoltage(), idle.batteryVoltage());
  EXPECT_LT(idle.batteryCharge(), 1.0) << "the board itself draws current";
  const int ticks = std::get<SupplyAnswer>(std::get<Answer>(parseAnswer(ask(idle, "GADC UB")))).ticks;
  EXPECT_NEAR(supplyTicksToVolt(ticks, 23.0, 1.5), idle.batteryVoltage(), 0.05);
}

TEST(Tmc200Emulator, ThermalCutOutWithHysteresis) {
  Tmc200Emulator e;
  configure(e);
  ASSERT_EQ(ask(e, "STSCO M1 40 30"), "OK\r\n");
  e.setExternalTorque(0, -0.15);  // a wheel pushed against a wall
  ask(e, "SV 300 0 0");
  bool cut = false;
  for (int i = 0; i < 600 && !cut; ++i) {
    e.advance(50ms);
    cut = e.motors()[0].thermal_cutout;
  }
  ASSERT_TRUE(cut) << "T = " << e.motors()[0].temperature_c;
  EXPECT_GE(e.motors()[0].temperature_c, 40.0 - 0.5);
  EXPECT_EQ(feedbackOf(ask(e, "SV 300 0 0")).cutout_flags.value_or(0), 4) << "bit 2 = motor 1";
  EXPECT_EQ(e.motors()[0].current_a, 0.0);
  e.setExternalTorque(0, 0.0);
  // Cooling: still cut out between 30 and 40 °C, back on below 30 °C.
  bool seen_hysteresis = false;
  for (int i = 0; i < 2000 && e.motors()[0].thermal_cutout; ++i) {
    e.advance(50ms);
    if (e.motors()[0].temperature_c < 39.0 && e.motors()[0].thermal_cutout) seen_hysteresis = true;
  }
  EXPECT_TRUE(seen_hysteresis);
  EXPECT_FALSE(e.motors()[0].thermal_cutout);
  EXPECT_LT(e.motors()[0].temperature_c, 30.0 + 0.5);
  const auto wtem = std::get<TemperatureAnswer>(std::get<Answer>(parseAnswer(ask(e, "GWTEM"))));
  EXPECT_NEAR(wtem.celsius[0], e.motors()[0].temperature_c, 0.51);
}

TEST(Tmc200Emulator, WatchdogStopsTheMotorsAfterSilence) {
  Tmc200Emulator e;
  configure(e);
  ASSERT_EQ(ask(e, "SMZNM 10"), "OK\r\n");  // 100 ms
  for (int i = 0; i < 50; ++i) {
    ask(e, "SV 600 600 600");
    e.advance(20ms);
  }
  EXPECT_GT(e.wheelSpeeds()[0], 1.0);
  ask(e, "SV 600 600 600");
  EXPECT_FALSE(e.watchdogStopped());
  e.advance(99ms);
  EXPECT_FALSE(e.watchdogStopped()) << "not yet 100 ms since the last command";
  e.advance(2ms);
  EXPECT_TRUE(e.watchdogStopped());
  e.advance(400ms);
  for (double v : e.wheelSpeeds()) EXPECT_LT(std::abs(v), 0.02);
  // The next SV ends the stop.
  for (int i = 0; i < 50; ++i) {
    ask(e, "SV 600 600 600");
    e.advance(20ms);
  }
  EXPECT_FALSE(e.watchdogStopped());
  EXPECT_GT(e.wheelSpeeds()[0], 1.0);
  EXPECT_EQ(e.counters().watchdog_trips, 1u);
}

TEST(Tmc200Emulator, ResetForgetsTheConfigurationAndIsSilentFor100Ms) {
  Tmc200Emulator e;
  configure(e);
  ASSERT_EQ(ask(e, "SMZNM 10"), "OK\r\n");
  EXPECT_EQ(ask(e, "SRESET TMC"), "") << "no answer to a reset";
  e.advance(50ms);
  EXPECT_TRUE(e.rebooting());
  EXPECT_EQ(ask(e, "GMODE"), "");
  e.advance(51ms);
  EXPECT_FALSE(e.rebooting());
  EXPECT_EQ(ask(e, "GMODE"), "MODE 0\r\n");
  EXPECT_EQ(ask(e, "GVREG M2"), "VREG M2 0 0 0\r\n");
  EXPECT_EQ(ask(e, "SV 1 1 1"), "OK\r\n") << "SSEND back to 0";
  EXPECT_EQ(e.watchdogTicks(), 0);
  EXPECT_EQ(e.counters().resets, 1u);
  EXPECT_EQ(e.counters().lines_ignored, 1u);
}

TEST(Tmc200Emulator, KickPulsesAreTimedOnPort1) {
  Tmc200Emulator e;
  e.advance(1s);
  ASSERT_EQ(ask(e, "SP1L 3"), "OK\r\n");
  e.advance(12ms);
  ASSERT_EQ(ask(e, "SP1L 0"), "OK\r\n");
  ask(e, "SP1L 1");
  e.advance(3ms);
  ask(e, "SP1L 0");
  ask(e, "SP1L 2");  // the level bit alone does not fire
  ask(e, "SP1L 0");
  const auto events = e.takeKickEvents();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].start, 1s);
  EXPECT_EQ(events[0].duration, 12ms);
  EXPECT_TRUE(events[0].high_level);
  EXPECT_EQ(events[1].duration, 3ms);
  EXPECT_FALSE(events[1].high_level);
  EXPECT_TRUE(e.takeKickEvents().empty());
}

std::string scriptedRun(std::uint64_t seed) {
  EmulatorConfig cfg;
  cfg.faults.seed = seed;
  cfg.faults.drop_answer = 0.2;
  cfg.faults.garble_byte = 0.2;
  cfg.faults.delay = 0.2;
  Tmc200Emulator e(cfg);
  std::string out;
  for (int i = 0; i < 200; ++i) {
    e.receive("SV " + std::to_string(i % 100) + " 0 0\n");
    e.advance(20ms);
    out += e.takeOutput();
  }
  return out;
}

TEST(Tmc200Emulator, RandomFaultsAreReproducibleForASeed) {
  EXPECT_EQ(scriptedRun(7), scriptedRun(7));
  EXPECT_NE(scriptedRun(7), scriptedRun(8));
  EmulatorConfig cfg;
  cfg.faults.drop_answer = 0.2;
  cfg.faults.reset = 0.01;
  Tmc200Emulator e(cfg);
  for (int i = 0; i < 500; ++i) {
    e.receive("GMODE\n");
    e.advance(20ms);
  }
  EXPECT_GT(e.counters().answers_dropped, 50u);
  EXPECT_GT(e.counters().resets, 0u);
}

TEST(Tmc200Emulator, OneShotFaults) {
  Tmc200Emulator e;
  e.injectFault(Fault::kDropAnswer);
  EXPECT_EQ(ask(e, "GMODE"), "");
  e.injectFault(Fault::kGarbleAnswer);
  const std::string garbled = ask(e, "GMODE");
  ASSERT_EQ(garbled.size(), std::string("MODE 0\r\n").size());
  EXPECT_NE(garbled, "MODE 0\r\n");
  EXPECT_TRUE(std::holds_alternative<ParseError>(parseAnswer(garbled)));
  e.injectFault(Fault::kDelayAnswer);
  EXPECT_EQ(ask(e, "GMODE"), "");
  EXPECT_EQ(ask(e, "SP1L 0"), "") << "nothing overtakes a delayed answer";
  e.advance(29ms);
  EXPECT_EQ(e.takeOutput(), "");
  e.advance(1ms);
  EXPECT_EQ(e.takeOutput(), "MODE 0\r\nOK\r\n");
}

TEST(Tmc200Emulator, InjectedWheelDynamicsReplaceTheMotorModel) {
  std::vector<WheelHookInput> calls;
  EmulatorConfig cfg;
  cfg.wheel_hook = [&](const WheelHookInput& in) {
    calls.push_back(in);
    WheelHookOutput out;
    out.wheel_speed_mps = {0.5, -0.25, 0.0};
    out.motor_current_a = {1.0, 1.0, 0.0};
    return out;
  };
  Tmc200Emulator e(cfg);
  configure(e);
  ask(e, "SV 512 0 -1024");
  e.advance(10ms);
  ASSERT_EQ(calls.size(), 10u) << "one call per 1 ms physics step";
  const double full = WheelUnits::attempto().maxWheelSpeed();
  EXPECT_NEAR(calls.back().setpoint_mps[0], full / 2, 1e-9);
  EXPECT_NEAR(calls.back().setpoint_mps[2], -full, 1e-9);
  EXPECT_TRUE(calls.back().enabled[0]);
  EXPECT_DOUBLE_EQ(calls.back().dt, 0.001);
  const FeedbackAnswer fb = feedbackOf(ask(e, "SV 512 0 -1024"));
  ASSERT_TRUE(fb.velocity && fb.current);
  EXPECT_NEAR((*fb.velocity)[0], 0.5 / full * 1024, 0.6);
  EXPECT_NEAR((*fb.velocity)[1], -0.25 / full * 1024, 0.6);
  EXPECT_EQ((*fb.current)[0], 102);  // 1 A of 10 A full scale
}

TEST(Tmc200Emulator, ConfigurableLineEnd) {
  for (const char* end : {"\n", "\n\r"}) {
    EmulatorConfig cfg;
    cfg.line_end = end;
    Tmc200Emulator e(cfg);
    EXPECT_EQ(ask(e, "GMODE"), std::string("MODE 0") + end);
  }
  EmulatorConfig bad;
  bad.line_end = "\r\r";
  EXPECT_THROW(Tmc200Emulator{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace omni::hw::tmc200

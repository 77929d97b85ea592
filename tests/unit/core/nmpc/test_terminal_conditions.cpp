// The terminal-controller conditions (5.29–5.30) and (5.41–5.43): the thesis' parameters pass,
// violating ones are rejected, and at a solution the terminal constraints (5.31–5.32) hold.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/nmpc/nmpc_controller.hpp"
#include "core/nmpc/nmpc_params.hpp"
#include "core/paths/line_circle.hpp"

namespace omni::core {
namespace {

TEST(NmpcTerminalConditions, ThesisParametersSatisfyThem) {
  EXPECT_EQ(violatedTerminalCondition(NmpcParams::thesisOrthogonalProjection()), -1);
  EXPECT_EQ(violatedTerminalCondition(NmpcParams::thesisVirtualVehicle()), -1);
  EXPECT_EQ(violatedTerminalCondition(NmpcParams::thesisDribbling(0.2)), -1);
  EXPECT_NO_THROW(validate(NmpcParams::thesisOrthogonalProjection()));
  EXPECT_NO_THROW(validate(NmpcParams::thesisVirtualVehicle()));
  EXPECT_NO_THROW(validate(NmpcParams::thesisDribbling(0.2)));
}

// k − q − r·k² ≥ 0 holds exactly between the roots (1 ± √(1 − 4qr)) / (2r): for the thesis'
// y_e weights (q = 0.4, r = 0.2) between 0.4385 and 4.5616.
TEST(NmpcTerminalConditions, AcceptExactlyTheGainsBetweenTheQuadraticsRoots) {
  const double q = 0.4;
  const double r = 0.2;
  const double lo = (1.0 - std::sqrt(1.0 - 4.0 * q * r)) / (2.0 * r);
  const double hi = (1.0 + std::sqrt(1.0 - 4.0 * q * r)) / (2.0 * r);
  EXPECT_NEAR(lo, 0.4385, 1e-4);
  EXPECT_NEAR(hi, 4.5616, 1e-4);
  EXPECT_FALSE(terminalConditionHolds(lo - 0.01, q, r, 1.0));
  EXPECT_TRUE(terminalConditionHolds(lo + 0.01, q, r, 1.0));
  EXPECT_TRUE(terminalConditionHolds(2.0, q, r, 1.0));
  EXPECT_TRUE(terminalConditionHolds(hi - 0.01, q, r, 1.0));
  EXPECT_FALSE(terminalConditionHolds(hi + 0.01, q, r, 1.0));
  // 4qr > 1: no gain works.
  EXPECT_FALSE(terminalConditionHolds(1.0, 2.0, 0.2, 1.0));
  EXPECT_FALSE(terminalConditionHolds(2.5, 2.0, 0.2, 1.0));
}

TEST(NmpcTerminalConditions, ViolatingGainsAreRejectedNamingTheComponent) {
  NmpcParams op = NmpcParams::thesisOrthogonalProjection();
  op.terminal_gains[1] = 10.0;  // β − q22 − r22·β² = 10 − 1 − 10 < 0 (5.30)
  EXPECT_EQ(violatedTerminalCondition(op), 1);
  try {
    validate(op);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("terminal_gains[1]"), std::string::npos) << e.what();
  }
  NmpcParams vv = NmpcParams::thesisVirtualVehicle();
  vv.terminal_gains[2] = 1.5;  // γ − q33 − r33·γ² = 1.5 − 1.4 − 0.225 < 0 (5.43)
  EXPECT_EQ(violatedTerminalCondition(vv), 2);
  EXPECT_THROW(validate(vv), std::invalid_argument);
  vv.check_terminal_conditions = false;
  EXPECT_NO_THROW(validate(vv));
  // Only the formulation's components count: the third gain is unused by orthogonal projection.
  NmpcParams op3 = NmpcParams::thesisOrthogonalProjection();
  op3.terminal_gains[2] = 100.0;
  EXPECT_EQ(violatedTerminalCondition(op3), -1);
}

TEST(NmpcTerminalConditions, OtherParametersAreValidated) {
  const auto rejects = [](auto change) {
    NmpcParams p = NmpcParams::thesisVirtualVehicle();
    change(p);
    EXPECT_THROW(validate(p), std::invalid_argument);
  };
  rejects([](NmpcParams& p) { p.horizon_steps = 0; });
  rejects([](NmpcParams& p) { p.horizon_steps = kMaxHorizonSteps + 1; });
  rejects([](NmpcParams& p) { p.control_steps = p.horizon_steps + 1; });
  rejects([](NmpcParams& p) { p.tau = 0.0; });
  rejects([](NmpcParams& p) { p.q[2] = 0.0; });
  rejects([](NmpcParams& p) { p.r[0] = std::nan(""); });
  rejects([](NmpcParams& p) { p.desired_speed = 3.0; });
  rejects([](NmpcParams& p) { p.delay = -0.1; });
  rejects([](NmpcParams& p) { p.max_cpu_time = 0.0; });
  rejects([](NmpcParams& p) { p.dribbling = true; });  // dribbling is orthogonal projection
}

// (5.31–5.32) / (5.44–5.45) at the solution: the terminal controller's lateral input is
// admissible and its wheel speeds are within the limit.
TEST(NmpcTerminalConditions, SolutionsSatisfyTheTerminalConstraints) {
  const auto line = std::make_shared<LinePath>(Vec2(-3.0, 0.0), Vec2(6.0, 0.0));
  for (NmpcParams p : std::vector<NmpcParams>{NmpcParams::thesisOrthogonalProjection(),
                       NmpcParams::thesisVirtualVehicle()}) {
    p.max_cpu_time = 10.0;
    NmpcController controller(p, line);
    for (double offset : {-0.4, -0.1, 0.0, 0.2, 0.45}) {
      for (double heading : {-1.0, 0.0, 0.8}) {
        const NmpcResult r = controller.solve({0.0, offset, heading}, 3.0);
        ASSERT_TRUE(r.solved()) << offset << " " << heading;
        EXPECT_LE(std::abs(r.prediction.terminal_sin_alpha), kMaxSinAlphaE + 1e-6);
        EXPECT_LE(r.prediction.terminal_wheel_speeds.cwiseAbs().maxCoeff(),
                  p.geometry.max_wheel_speed + 1e-6);
      }
    }
  }
}

}  // namespace
}  // namespace omni::core

#include "control/pid.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace c2f::control;

TEST(Pid, ProportionalOnly) {
  Pid pid({.kp = 2.0});
  EXPECT_DOUBLE_EQ(pid.update(0.5, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(pid.update(-0.25, 0.1), -0.5);
}

TEST(Pid, IntegralAccumulatesAndIsClamped) {
  Pid pid({.ki = 1.0, .integral_clamp = 0.3});
  EXPECT_NEAR(pid.update(1.0, 0.1), 0.1, 1e-12);
  EXPECT_NEAR(pid.update(1.0, 0.1), 0.2, 1e-12);
  for (int i = 0; i < 10; ++i) pid.update(1.0, 0.1);
  EXPECT_NEAR(pid.integral(), 0.3, 1e-12);
  EXPECT_NEAR(pid.update(-1.0, 0.1), 0.2, 1e-12);
}

TEST(Pid, ErrorAndOutputClamps) {
  Pid pid({.kp = 1.0, .error_clamp = 0.2});
  EXPECT_DOUBLE_EQ(pid.update(5.0, 1.0), 0.2);
  Pid out({.kp = 10.0, .output_clamp = 1.5});
  EXPECT_DOUBLE_EQ(out.update(-1.0, 1.0), -1.5);
}

TEST(Pid, DerivativeZeroOnFirstStepThenFiltered) {
  Pid raw({.kd = 1.0});
  EXPECT_DOUBLE_EQ(raw.update(1.0, 0.1), 0.0);
  EXPECT_NEAR(raw.update(2.0, 0.1), 10.0, 1e-9);  // (2 - 1) / 0.1

  Pid filtered({.kd = 1.0, .derivative_tau_s = 0.1});
  filtered.update(1.0, 0.1);
  // alpha = dt / (tau + dt) = 0.5: half of the raw derivative on the first sample.
  EXPECT_NEAR(filtered.update(2.0, 0.1), 5.0, 1e-9);
  EXPECT_NEAR(filtered.update(2.0, 0.1), 2.5, 1e-9);  // raw 0, decays toward it
}

TEST(Pid, ResetForgetsState) {
  Pid pid({.kp = 0, .ki = 1.0, .kd = 1.0});
  pid.update(1.0, 1.0);
  pid.update(3.0, 1.0);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  EXPECT_DOUBLE_EQ(pid.update(2.0, 1.0), 2.0);  // integral only, no derivative kick
}

TEST(Pid, IsAValueType) {
  Pid a({.ki = 1.0});
  a.update(1.0, 1.0);
  Pid b = a;
  b.update(1.0, 1.0);
  EXPECT_DOUBLE_EQ(a.integral(), 1.0);
  EXPECT_DOUBLE_EQ(b.integral(), 2.0);
}

TEST(Pid, RejectsBadSampleTime) {
  Pid pid({.kp = 1.0});
  EXPECT_THROW(pid.update(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(pid.update(1.0, -0.1), std::invalid_argument);
  EXPECT_THROW(pid.update(1.0, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Pid, ClosedLoopConvergesOnFirstOrderPlant) {
  // x' = u, PI control to reference 1.
  Pid pid({.kp = 2.0, .ki = 0.5});
  double x = 0;
  for (int i = 0; i < 400; ++i) x += pid.update(1.0 - x, 0.05) * 0.05;
  EXPECT_NEAR(x, 1.0, 1e-3);
}

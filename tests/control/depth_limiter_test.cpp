#include "control/depth_limiter.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace c2f::control {
namespace {

const DepthLimits kLimits{.taper_start_m = 0.0025, .limit_m = 0.0035, .retreat_to_m = 0.0015};

SensorMove Push() { return {.forward_m = 0.003, .normal_m = 0.0004, .lateral_m = 0.001, .yaw_rad = 0.05}; }

TEST(DepthLimiter, ShallowContactLeavesTheMoveAlone) {
  const LimitedMove m = limit_depth(Push(), 0.0012, kLimits);
  EXPECT_FALSE(m.over_limit);
  EXPECT_DOUBLE_EQ(m.move.forward_m, 0.003);
  EXPECT_DOUBLE_EQ(m.move.normal_m, 0.0004);
}

TEST(DepthLimiter, TaperShrinksTheForwardStepLinearlyAndDropsPressing) {
  const LimitedMove m = limit_depth(Push(), 0.003, kLimits);
  EXPECT_FALSE(m.over_limit);
  EXPECT_NEAR(m.move.forward_m, 0.0015, 1e-12);  // half way between 2.5 and 3.5 mm
  EXPECT_DOUBLE_EQ(m.move.normal_m, 0.0);
  SensorMove retreating = Push();
  retreating.normal_m = -0.0007;
  EXPECT_DOUBLE_EQ(limit_depth(retreating, 0.003, kLimits).move.normal_m, -0.0007);
}

TEST(DepthLimiter, AtTheLimitTheMoveRetreatsToTheReference) {
  for (double depth : {0.0035, 0.005}) {
    const LimitedMove m = limit_depth(Push(), depth, kLimits);
    EXPECT_TRUE(m.over_limit);
    EXPECT_DOUBLE_EQ(m.move.forward_m, 0.0);
    EXPECT_NEAR(m.move.normal_m, -(depth - 0.0015), 1e-12);
    // The net advance along x_S takes the dome back to the reference depth.
    EXPECT_NEAR(depth + m.move.forward_m + m.move.normal_m, 0.0015, 1e-12);
    EXPECT_DOUBLE_EQ(m.move.lateral_m, 0.001);
    EXPECT_DOUBLE_EQ(m.move.yaw_rad, 0.05);
  }
}

TEST(DepthLimiter, NeverAdvancesFurtherThanCommanded) {
  for (double depth = 0; depth < 0.006; depth += 0.0001) {
    const LimitedMove m = limit_depth(Push(), depth, kLimits);
    EXPECT_LE(m.move.forward_m + m.move.normal_m, 0.003 + 0.0004 + 1e-12) << depth;
    if (depth >= 0.0025) {
      EXPECT_LE(m.move.normal_m, 0.0) << depth;
    }
  }
}

TEST(DepthLimiter, ABackOffIsKept) {
  SensorMove back{.forward_m = -0.006};
  EXPECT_DOUBLE_EQ(limit_depth(back, 0.004, kLimits).move.forward_m, -0.006);
  EXPECT_DOUBLE_EQ(limit_depth(back, 0.003, kLimits).move.forward_m, -0.006);
}

TEST(DepthLimiter, RejectsLimitsOutOfOrder) {
  EXPECT_THROW(limit_depth(Push(), 0.001, DepthLimits{.taper_start_m = 0.004, .limit_m = 0.0035}),
               std::invalid_argument);
  EXPECT_THROW(limit_depth(Push(), 0.001, DepthLimits{.taper_start_m = 0.001, .limit_m = 0.002, .retreat_to_m = 0.001}),
               std::invalid_argument);
}

}  // namespace
}  // namespace c2f::control

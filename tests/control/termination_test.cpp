#include "control/termination.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::kPi;

TEST(Termination, Stage1Radius) {
  EXPECT_TRUE(stage1_done({0.10, 0.0}, {0.12, 0.0}, 0.03));
  EXPECT_FALSE(stage1_done({0.10, 0.0}, {0.14, 0.0}, 0.03));
}

TEST(Termination, SignedDistanceToTargetLine) {
  const c2f::geometry::Pose2 target{0.1, 0.2, 0.0};
  EXPECT_NEAR(signed_distance_to_target_line({0.5, 0.25}, target), 0.05, 1e-12);
  EXPECT_NEAR(signed_distance_to_target_line({-0.5, 0.15}, target), -0.05, 1e-12);
  const c2f::geometry::Pose2 vertical{0, 0, kPi / 2};
  EXPECT_NEAR(signed_distance_to_target_line({0.1, 3.0}, vertical), -0.1, 1e-12);
}

TEST(Termination, Stage2OnSignChangeOrTolerance) {
  EXPECT_FALSE(stage2_done(0.02, 0.01, 0.001));
  EXPECT_TRUE(stage2_done(0.02, 0.0005, 0.001));
  EXPECT_TRUE(stage2_done(0.002, -0.003, 0.001));
  EXPECT_TRUE(stage2_done(-0.002, 0.003, 0.001));
  EXPECT_FALSE(stage2_done(-0.02, -0.01, 0.001));
}

TEST(Termination, Stage3AlongPushLine) {
  EXPECT_NEAR(remaining_along_push_line({0, 0}, {0.05, 0.01}, 0.0), 0.05, 1e-12);
  EXPECT_FALSE(stage3_done({0, 0}, {0.05, 0.0}, 0.0, 0.001));
  EXPECT_TRUE(stage3_done({0.0495, 0}, {0.05, 0.0}, 0.0, 0.001));
  EXPECT_TRUE(stage3_done({0.06, 0}, {0.05, 0.0}, 0.0, 0.001));  // overshoot
  EXPECT_FALSE(stage3_done({0, 0.06}, {0, 0.0}, -kPi / 2, 0.001));
}

TEST(Termination, SingleStageEndEffectorDistance) {
  EXPECT_TRUE(single_stage_done({0.3, 0.1}, {0.31, 0.1}, 0.02));
  EXPECT_FALSE(single_stage_done({0.3, 0.1}, {0.33, 0.1}, 0.02));
}

#include "control/termination.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::kPi;

TEST(Termination, Stage1Radius) {
  EXPECT_TRUE(stage1_done({0.10, 0.0}, {0.12, 0.0}, 0.03));
  EXPECT_FALSE(stage1_done({0.10, 0.0}, {0.14, 0.0}, 0.03));
}

TEST(Termination, Stage1EndsWhenTheObjectPassesTheTarget) {
  EXPECT_FALSE(stage1_passing_target(0.070, 0.070, 0.002));
  EXPECT_FALSE(stage1_passing_target(0.0715, 0.070, 0.002));
  EXPECT_TRUE(stage1_passing_target(0.0725, 0.070, 0.002));
}

TEST(Termination, SignedDistanceToTargetLine) {
  const c2f::geometry::Pose2 target{0.1, 0.2, 0.0};
  EXPECT_NEAR(signed_distance_to_target_line({0.5, 0.25}, target), 0.05, 1e-12);
  EXPECT_NEAR(signed_distance_to_target_line({-0.5, 0.15}, target), -0.05, 1e-12);
  const c2f::geometry::Pose2 vertical{0, 0, kPi / 2};
  EXPECT_NEAR(signed_distance_to_target_line({0.1, 3.0}, vertical), -0.1, 1e-12);
}

TEST(Termination, Stage2OnSignChangeOrTolerance) {
  // Line y = 0.1 (target orientation along x); pushing -y from above it.
  const c2f::geometry::Pose2 line{0.3, 0.1, 0.0};
  const double down = -kPi / 2;
  EXPECT_FALSE(stage2_done({0.25, 0.12}, line, down, 0.001));
  EXPECT_TRUE(stage2_done({0.25, 0.1005}, line, down, 0.001));
  // Already past the line (an estimate that starts on the far side) counts as reached, so the
  // push never runs away from the line.
  EXPECT_TRUE(stage2_done({0.25, 0.097}, line, down, 0.001));
  EXPECT_FALSE(stage2_done({0.25, 0.097}, line, kPi / 2, 0.0025));
  // A hexagon pushed at -60 deg: the distance to go is measured along the push.
  EXPECT_NEAR(remaining_to_target_line({0.25, 0.12}, line, -kPi / 3), 0.02 / std::sin(kPi / 3), 1e-12);
  EXPECT_TRUE(std::isinf(remaining_to_target_line({0.25, 0.12}, line, 0.0)));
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

#include "control/target_alignment.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::deg_to_rad;
using c2f::geometry::kPi;

TEST(TargetAlignment, BearingToPointInSensorFrame) {
  EXPECT_NEAR(bearing_to_point_rad({0, 0, 0}, {1, 0}), 0.0, 1e-12);
  EXPECT_NEAR(bearing_to_point_rad({0, 0, 0}, {1, 1}), kPi / 4, 1e-12);
  EXPECT_NEAR(bearing_to_point_rad({1, 1, kPi / 2}, {0, 1}), kPi / 2, 1e-12);
  EXPECT_NEAR(bearing_to_point_rad({0, 0, deg_to_rad(170)}, {-1, -0.2}), deg_to_rad(180 + 11.3099 - 170), 1e-5);
}

TEST(TargetAlignment, BearingOfDirectionWraps) {
  EXPECT_NEAR(bearing_of_direction_rad({0, 0, deg_to_rad(170)}, deg_to_rad(-170)), deg_to_rad(20), 1e-12);
}

TEST(TargetAlignment, Stage2DirectionPointsAtTheTargetLine) {
  // Target orientation along x: the line is y = 0.5. From below, push +y; from above, -y.
  const c2f::geometry::Pose2 target{1.0, 0.5, 0.0};
  EXPECT_NEAR(stage2_push_direction_rad({0.8, 0.3}, target, 4), kPi / 2, 1e-12);
  EXPECT_NEAR(stage2_push_direction_rad({1.3, 0.9}, target, 4), -kPi / 2, 1e-12);
  const c2f::geometry::Pose2 diagonal{0, 0, kPi / 4};
  EXPECT_NEAR(stage2_push_direction_rad({1, 0}, diagonal, 4), 3 * kPi / 4, 1e-12);
  // Round objects and octagons have a face normal across the line too.
  EXPECT_NEAR(stage2_push_direction_rad({0.8, 0.3}, target, 0), kPi / 2, 1e-12);
  EXPECT_NEAR(stage2_push_direction_rad({0.8, 0.3}, target, 8), kPi / 2, 1e-12);
}

TEST(TargetAlignment, Stage2PushesAHexagonAlongAFaceNormalTowardTheTarget) {
  // A hexagon at the target orientation (faces at 0, 60, 120 deg) has no face across a line
  // along x: it is pushed 30 deg off the normal, on the side that advances toward the target.
  const c2f::geometry::Pose2 target{1.0, 0.5, 0.0};
  EXPECT_NEAR(stage2_push_direction_rad({0.8, 0.3}, target, 6), deg_to_rad(60), 1e-12);
  EXPECT_NEAR(stage2_push_direction_rad({1.2, 0.3}, target, 6), deg_to_rad(120), 1e-12);
  EXPECT_NEAR(stage2_push_direction_rad({0.8, 0.7}, target, 6), deg_to_rad(-60), 1e-12);
  EXPECT_NEAR(stage2_push_direction_rad({1.2, 0.7}, target, 6), deg_to_rad(-120), 1e-12);
}

TEST(TargetAlignment, TargetLeftMovesRight) {
  TargetAlignment align({.kp = 0.01});
  EXPECT_NEAR(align.update(0.2, 0.0, 1.0), -0.002, 1e-12);
  align.reset();
  EXPECT_GT(align.update(-0.2, 0.0, 1.0), 0.0);
  align.reset();
  // Error is wrapped: bearing 179° against reference -179° is a -2° error.
  EXPECT_NEAR(align.update(deg_to_rad(179), deg_to_rad(-179), 1.0), 0.01 * deg_to_rad(2), 1e-12);
}

TEST(TargetAlignment, LateralMoveHoldsTheOffset) {
  EXPECT_NEAR(lateral_move_to_offset_m(0.006, 0.002, 0.01), 0.004, 1e-12);
  // The desired offset is kept on the face.
  EXPECT_NEAR(lateral_move_to_offset_m(-0.03, 0.0, 0.01), -0.01, 1e-12);
  EXPECT_NEAR(lateral_move_to_offset_m(0.0, 0.005, 0.01), -0.005, 1e-12);
}

TEST(TargetAlignment, Stage2FallBackDirectionsAllCloseOnTheLine) {
  const c2f::geometry::Pose2 target{1.0, 0.5, 0.0};
  const std::vector<double> hexagon = stage2_push_directions_rad({0.8, 0.3}, target, 6);
  ASSERT_EQ(hexagon.size(), 2u);
  EXPECT_NEAR(hexagon[0], deg_to_rad(60), 1e-12);
  EXPECT_NEAR(hexagon[1], deg_to_rad(120), 1e-12);
  const std::vector<double> box = stage2_push_directions_rad({0.8, 0.3}, target, 4);
  ASSERT_EQ(box.size(), 1u);
  EXPECT_NEAR(box[0], kPi / 2, 1e-12);
}

TEST(TargetAlignment, LinePursuitAimsAheadOfTheFootOnTheLine) {
  // Line y = 0 along +x through the target (1, 0); object centre at (0.5, 0.03), sensor heading 0.
  const c2f::geometry::Pose2 sensor{0.45, 0.03, 0.0};
  EXPECT_NEAR(line_pursuit_bearing_rad(sensor, {0.5, 0.03}, {1.0, 0.0}, 0.0, 0.03), -kPi / 4, 1e-12);
  // On the line and heading along it: nothing to correct; a longer lookahead turns less.
  EXPECT_NEAR(line_pursuit_bearing_rad({0.45, 0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0}, 0.0, 0.03), 0.0, 1e-12);
  EXPECT_GT(line_pursuit_bearing_rad(sensor, {0.5, 0.03}, {1.0, 0.0}, 0.0, 0.09), -kPi / 4);
  // Measured from the sensor's heading: turned 10 deg left of the line, the bearing is 10 deg right.
  EXPECT_NEAR(line_pursuit_bearing_rad({0.45, 0.0, deg_to_rad(10)}, {0.5, 0.0}, {1.0, 0.0}, 0.0, 0.03), deg_to_rad(-10),
              1e-12);
}

TEST(TargetAlignment, Stage3LookaheadGrowsOverTheLastStretch) {
  EXPECT_NEAR(stage3_lookahead_m(0.03, 0.05), 0.03, 1e-12);
  EXPECT_NEAR(stage3_lookahead_m(0.03, 0.03), 0.03, 1e-12);
  EXPECT_NEAR(stage3_lookahead_m(0.03, 0.015), 0.06, 1e-12);
  EXPECT_NEAR(stage3_lookahead_m(0.03, 0.0), 0.09, 1e-12);
  EXPECT_NEAR(stage3_lookahead_m(0.03, -0.01), 0.09, 1e-12);
}

TEST(TargetAlignment, BearingWithinTurnKeepsTheHeadingNearTheFirst) {
  const double first = deg_to_rad(-18), max_turn = deg_to_rad(5);
  // The target asks for a heading of -50 deg: only -23 deg is allowed.
  EXPECT_NEAR(bearing_within_turn_rad(first, deg_to_rad(-32), first, max_turn), deg_to_rad(-5), 1e-12);
  // Already turned to -25 deg (past the limit): steer back to -23.
  EXPECT_NEAR(bearing_within_turn_rad(deg_to_rad(-25), deg_to_rad(-25), first, max_turn), deg_to_rad(2), 1e-12);
  // Within the limit the bearing is unchanged.
  EXPECT_NEAR(bearing_within_turn_rad(first, deg_to_rad(3), first, max_turn), deg_to_rad(3), 1e-12);
  // Across +-180 deg.
  EXPECT_NEAR(bearing_within_turn_rad(deg_to_rad(178), deg_to_rad(4), deg_to_rad(178), max_turn), deg_to_rad(4), 1e-12);
}

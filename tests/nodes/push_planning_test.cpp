#include "nodes/push_planning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "geometry/units.hpp"

namespace {

using namespace c2f;

// The MG400's dome: 20 mm radius, its centre 40 mm ahead of the flange; pushing at 20 mm.
control::PushPlanParams mg400_params() {
  control::PushPlanParams p;
  p.sensor_height_m = 0.02;
  p.dome_radius_m = 0.02;
  p.p_FlangeSensor_m = {0.04, 0.0, -0.05};
  return p;
}

const control::Footprint kCube{0.05, 0.05, 4};
const geometry::Pose4 kHome{0.30, 0.0, 0.25, 0.0};

TEST(FirstReachablePlan, ShortensTheStandoffWhenOnlyThePreContactPoseIsTooClose) {
  // Cube at x = 262 mm pushed along +x: the flange touches at 177 mm from the base axis, but
  // 10 mm back it would be at 167 mm, inside the 170 mm inner reach.
  const nodes::SkillWorkspace workspace;
  const geometry::Pose2 cube{0.262, 0.0, 0.0};
  const std::vector<double> directions{0.0, geometry::kPi / 2};
  const control::PushPlanParams params = mg400_params();
  const control::PushPlan full = control::plan_push(kHome, cube, kCube, 0.0, params);
  ASSERT_TRUE(workspace.reaches(full.contact_pose));
  ASSERT_FALSE(workspace.reaches(full.pre_contact_pose));

  const nodes::ReachablePlan chosen = nodes::first_reachable_plan(kHome, cube, kCube, directions, params, workspace);
  EXPECT_DOUBLE_EQ(chosen.direction_rad, 0.0);  // not the side face
  EXPECT_TRUE(workspace.reaches(chosen.plan.pre_contact_pose));
  // Half the standoff: the pre-contact pose is 5 mm behind the contact pose.
  EXPECT_NEAR(chosen.plan.contact_pose.x_m - chosen.plan.pre_contact_pose.x_m, 0.005, 1e-9);
}

TEST(FirstReachablePlan, TakesTheNextDirectionWhenTheContactPoseItselfIsOutOfReach) {
  // At x = 250 mm even the contact pose (flange at 165 mm) is inside the inner reach.
  const nodes::SkillWorkspace workspace;
  const geometry::Pose2 cube{0.25, 0.0, 0.0};
  const std::vector<double> directions{0.0, geometry::kPi / 2};
  const nodes::ReachablePlan chosen =
      nodes::first_reachable_plan(kHome, cube, kCube, directions, mg400_params(), workspace);
  EXPECT_NEAR(chosen.direction_rad, geometry::kPi / 2, 1e-12);
  EXPECT_TRUE(workspace.reaches(chosen.plan.contact_pose));
  EXPECT_TRUE(workspace.reaches(chosen.plan.pre_contact_pose));
}

TEST(FirstReachablePlan, KeepsTheFullStandoffWhenItIsReached) {
  const nodes::SkillWorkspace workspace;
  const geometry::Pose2 cube{0.33, 0.0, 0.0};
  const nodes::ReachablePlan chosen = nodes::first_reachable_plan(kHome, cube, kCube, {0.0}, mg400_params(), workspace);
  EXPECT_NEAR(chosen.plan.contact_pose.x_m - chosen.plan.pre_contact_pose.x_m, 0.01, 1e-9);
}

}  // namespace

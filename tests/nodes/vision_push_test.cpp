// VisionPush, the vision-only baseline's push (nodes/vision_push.hpp), against the ODE cell:
// it moves the object toward the target without a tactile reading.
#include "nodes/vision_push.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/units.hpp"
#include "skill_harness.hpp"

namespace c2f::nodes::testing {
namespace {

using bt::NodeStatus;

TEST(VisionPush, BlindPushEndMovesTheContactPoseAlongTheDirection) {
  const geometry::Pose4 end = blind_push_end({0.2, 0.1, 0.07, 0.3}, geometry::kPi / 2, 0.05);
  EXPECT_NEAR(end.x_m, 0.2, 1e-12);
  EXPECT_NEAR(end.y_m, 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(end.z_m, 0.07);
  EXPECT_DOUBLE_EQ(end.r_rad, 0.3);
}

TEST(VisionPush, PushesTheObjectTowardTheTargetFromTheVisionEstimate) {
  SkillHarness h(kScene, {0.27, 0.0, 0.0}, 1, "cuboid");
  h.set("target", "350;0;0");
  h.load(R"(<Sequence>
      <CoarseReach look_from="300;0;250;0"/>
      <VisionPush target="{target}"/>
    </Sequence>)");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  // 80 mm pushed blind: within a few millimetres of the target, never past it by much.
  EXPECT_NEAR(h.object_pose().x_m, 0.35, 0.006);
  EXPECT_NEAR(h.object_pose().y_m, 0.0, 0.006);
}

TEST(VisionPush, DoesNotMoveWhenTheEstimateIsAtTheTarget) {
  SkillHarness h(kScene, {0.30, 0.0, 0.0}, 1, "cuboid");
  h.set("target", "300;0;0");
  h.set("object_pose", "300;0;0");
  h.set("object_size", "50;50;50;4");
  const geometry::Pose4 before = h.robot().end_effector_pose();
  h.load(R"(<VisionPush target="{target}"/>)");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  EXPECT_NEAR(h.robot().end_effector_pose().x_m, before.x_m, 1e-9);
  EXPECT_NEAR(h.object_pose().x_m, 0.30, 1e-4);
}

TEST(VisionPush, RejectsABadTolerance) {
  SkillHarness h(kScene, {0.30, 0.0, 0.0}, 1, "cuboid");
  h.set("target", "350;0;0");
  h.set("object_pose", "300;0;0");
  h.set("object_size", "50;50;50;4");
  h.load(R"(<VisionPush target="{target}" tolerance_mm="0"/>)");
  EXPECT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(h.context().last_failure.find("tolerance_mm"), std::string::npos) << h.context().last_failure;
}

}  // namespace
}  // namespace c2f::nodes::testing

// The one lookup of a trial's target on the root blackboard.
#include "app/blackboard_target.hpp"

#include <gtest/gtest.h>

#include "nodes/pose_ports.hpp"

namespace c2f::app {
namespace {

TEST(BlackboardTarget, OwnEntryFirstThenTheSharedTargetForOneObject) {
  auto bb = bt::Blackboard::create();
  EXPECT_FALSE(object_target(*bb, "cube", 1));
  bb->set("target", geometry::Pose2{0.3, 0.0, 0.0});
  ASSERT_TRUE(object_target(*bb, "cube", 1));
  EXPECT_DOUBLE_EQ(object_target(*bb, "cube", 1)->x_m, 0.3);
  EXPECT_DOUBLE_EQ(object_target(*bb, "", 1)->x_m, 0.3);
  EXPECT_FALSE(object_target(*bb, "cube", 2));  // "target" is ambiguous among several objects
  bb->set("cube_target", geometry::Pose2{0.25, 0.1, 0.5});
  EXPECT_DOUBLE_EQ(object_target(*bb, "cube", 2)->y_m, 0.1);
  EXPECT_DOUBLE_EQ(object_target(*bb, "cube", 1)->x_m, 0.25);
  EXPECT_DOUBLE_EQ(object_target(*bb, "", 1)->x_m, 0.3);  // no name: "target" alone
}

TEST(BlackboardTarget, AnEntryWrittenAsTextIsParsed) {
  // A scene's <Blackboard> entry of a tree that declares no Pose2 port stays text until read.
  auto bb = bt::Blackboard::create();
  bb->set_from_string("target", "380;0;90");
  ASSERT_TRUE(object_target(*bb, "", 1));
  EXPECT_NEAR(object_target(*bb, "", 1)->x_m, 0.38, 1e-12);
}

TEST(BlackboardTarget, AnEntryThatIsNoPoseIsNoTarget) {
  auto bb = bt::Blackboard::create();
  bb->set("target", std::string("somewhere"));
  EXPECT_FALSE(object_target(*bb, "", 1));
}

}  // namespace
}  // namespace c2f::app

// The backends' rows of the skills' reports: start/end pairing, stages, kinds, units.
#include <gtest/gtest.h>

#include "app/skill_event_rows.hpp"

namespace c2f::app {
namespace {

nodes::SkillEventRecord event(double time_s, const std::string& path, const std::string& skill,
                              const std::string& kind) {
  return {time_s, path, skill, kind, kind == "failure" ? "lost contact" : ""};
}

TEST(SkillEventRows, PairsEachEndWithItsNodesLastStart) {
  SkillEventRows rows;
  EXPECT_FALSE(rows.row(event(1.0, "Main/PushStage2", "PushStage2", "start")));
  EXPECT_FALSE(rows.row(event(1.5, "Main/CoarseReach", "CoarseReach", "start")));
  const std::optional<db::SkillEvent> push = rows.row(event(4.0, "Main/PushStage2", "PushStage2", "failure"));
  ASSERT_TRUE(push);
  EXPECT_EQ(push->path, "Main/PushStage2");
  EXPECT_EQ(push->skill, "PushStage2");
  EXPECT_EQ(push->stage, 2);
  EXPECT_DOUBLE_EQ(push->start_time_s, 1.0);
  EXPECT_EQ(push->end_time_s, 4.0);
  EXPECT_EQ(push->result, "failure");
  EXPECT_EQ(push->details, "lost contact");
  const std::optional<db::SkillEvent> reach = rows.row(event(2.0, "Main/CoarseReach", "CoarseReach", "success"));
  ASSERT_TRUE(reach);
  EXPECT_FALSE(reach->stage);
  EXPECT_DOUBLE_EQ(reach->start_time_s, 1.5);
  // An end without a start runs from the end itself.
  const std::optional<db::SkillEvent> orphan = rows.row(event(7.0, "Main/PushStage3", "PushStage3", "halted"));
  ASSERT_TRUE(orphan);
  EXPECT_EQ(orphan->stage, 3);
  EXPECT_DOUBLE_EQ(orphan->start_time_s, 7.0);
}

TEST(SkillEventRows, SkillsStillRunningAtTheEndAreClosedOnce) {
  SkillEventRows rows;
  EXPECT_FALSE(rows.row(event(1.0, "Main/Seq/PushStage1", "PushStage1", "start")));
  ASSERT_TRUE(rows.row(event(2.0, "Main/Seq/PushStage1", "PushStage1", "success")));
  EXPECT_FALSE(rows.row(event(3.0, "Main/Seq/PushStage3", "PushStage3", "start")));
  // PushStage1 ended, so only PushStage3 is still open.
  const std::vector<db::SkillEvent> open = rows.close_open();
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0].skill, "PushStage3");
  EXPECT_EQ(open[0].result, "running");
  EXPECT_DOUBLE_EQ(open[0].start_time_s, 3.0);
  EXPECT_TRUE(rows.close_open().empty());
}

TEST(SkillEventRows, LocalisationAndSampleRowsInMillimetresAndDegrees) {
  nodes::LocalisationRecord l;
  l.time_s = 2.5;
  l.kind = "check";
  l.estimate = {0.27, -0.07, 0.5};
  const db::Localisation row = localisation_row(l);
  EXPECT_EQ(row.kind, "relocalise");
  EXPECT_DOUBLE_EQ(row.time_s, 2.5);
  EXPECT_DOUBLE_EQ(row.estimate_x_mm, 270.0);
  EXPECT_DOUBLE_EQ(row.estimate_y_mm, -70.0);
  EXPECT_FALSE(row.estimate_theta_deg);  // the caller's to add
  l.kind = "coarse";
  EXPECT_EQ(localisation_row(l).kind, "coarse");

  nodes::PushSampleRecord s;
  s.time_s = 3.0;
  s.stage = 1;
  s.end_effector = {0.25, 0.01, 0.015, -1.5707963267948966};
  s.contact_depth_m = 0.002;
  s.contact_angle_rad = 0.1;
  s.in_contact = false;
  EXPECT_FALSE(sample_row(s, {1.0, 2.0, 3.0}).contact_depth_mm);  // NULL without contact
  s.in_contact = true;
  const db::Sample sample = sample_row(s, {1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(sample.ee_x_mm, 250.0);
  EXPECT_DOUBLE_EQ(sample.ee_y_mm, 10.0);
  EXPECT_DOUBLE_EQ(sample.ee_z_mm, 15.0);
  EXPECT_NEAR(sample.ee_r_deg, -90.0, 1e-12);
  ASSERT_TRUE(sample.object);
  EXPECT_DOUBLE_EQ(sample.object->theta_deg, 3.0);
  EXPECT_EQ(sample.stage, 1);
  EXPECT_DOUBLE_EQ(*sample.contact_depth_mm, 2.0);
  EXPECT_NEAR(*sample.contact_angle_deg, 5.729577951308232, 1e-12);
}

}  // namespace
}  // namespace c2f::app

// Which object the vision skills act on (issue 14): the one a real robot expects (near, radius,
// size, faces), never simply the blob nearest the image centre; none or several matching fail
// the skill saying so. Checked against the ground truth, which the skills never see.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <opencv2/imgproc.hpp>
#include "geometry/units.hpp"
#include "nodes/learned_coarse_loop.hpp"
#include "nodes/vision.hpp"
#include "perception/segmentation.hpp"
#include "skill_harness.hpp"

namespace c2f::nodes::testing {
namespace {

using bt::NodeStatus;
using geometry::m_to_mm;
using geometry::mm_to_m;

SeenObject whole(double x_mm, double y_mm, double length_mm, double width_mm, int faces) {
  SeenObject o;
  o.centre_Table = {mm_to_m(x_mm), mm_to_m(y_mm)};
  perception::ObjectObservation obs;
  obs.pose = {mm_to_m(x_mm), mm_to_m(y_mm), 0};
  obs.length_m = mm_to_m(length_mm);
  obs.width_m = mm_to_m(width_mm);
  obs.faces = faces;
  o.observation = obs;
  return o;
}

SeenObject cut(double x_mm, double y_mm) {
  SeenObject o;
  o.centre_Table = {mm_to_m(x_mm), mm_to_m(y_mm)};
  o.blob.touches_border = true;
  return o;
}

ObjectExpectation near_mm(double x_mm, double y_mm, double radius_mm) {
  ObjectExpectation e;
  e.near_Table = {mm_to_m(x_mm), mm_to_m(y_mm)};
  e.radius_m = mm_to_m(radius_mm);
  return e;
}

TEST(SelectObject, TakesTheExpectedObjectNotTheOneNearestTheImageCentre) {
  // Seen in this order: the can under the camera first, the cuboid 75 mm off.
  const ObjectSelection s = select_object({whole(300, 0, 66, 66, 0), whole(280, 75, 50, 50, 4)}, near_mm(280, 75, 40));
  ASSERT_TRUE(s.object) << s.why;
  EXPECT_NEAR(m_to_mm(s.object->centre_Table.y()), 75, 1e-9);
}

TEST(SelectObject, SeveralMatchesFailNamingTheAmbiguity) {
  const ObjectSelection s = select_object({whole(300, 0, 66, 66, 0), whole(280, 75, 50, 50, 4)}, near_mm(290, 40, 100));
  EXPECT_FALSE(s.object);
  EXPECT_NE(s.why.find("ambiguous: 2 objects"), std::string::npos) << s.why;
  EXPECT_NE(s.why.find("(300, 0) mm"), std::string::npos) << s.why;
  EXPECT_NE(s.why.find("(280, 75) mm"), std::string::npos) << s.why;
}

TEST(SelectObject, SizeAndFacesTellNeighboursApart) {
  ObjectExpectation e = near_mm(290, 40, 100);
  e.faces = 4;
  const ObjectSelection by_faces = select_object({whole(300, 0, 66, 66, 0), whole(280, 75, 50, 50, 4)}, e);
  ASSERT_TRUE(by_faces.object) << by_faces.why;
  EXPECT_NEAR(m_to_mm(by_faces.object->centre_Table.y()), 75, 1e-9);
  e.faces.reset();
  e.length_m = mm_to_m(66);
  e.width_m = mm_to_m(66);
  const ObjectSelection by_size = select_object({whole(300, 0, 66, 66, 0), whole(280, 75, 50, 50, 4)}, e);
  ASSERT_TRUE(by_size.object) << by_size.why;
  EXPECT_NEAR(m_to_mm(by_size.object->centre_Table.y()), 0, 1e-9);
}

TEST(SelectObject, NoMatchFailsListingWhatWasSeen) {
  const ObjectSelection s = select_object({whole(300, 0, 66, 66, 0)}, near_mm(250, -90, 40));
  EXPECT_FALSE(s.object);
  EXPECT_NE(s.why.find("no object within 40 mm of (250, -90) mm"), std::string::npos) << s.why;
  EXPECT_NE(s.why.find("(300, 0) mm"), std::string::npos) << s.why;
  EXPECT_NE(select_object({}, near_mm(0, 0, 10)).why.find("no object in the camera image"), std::string::npos);
}

TEST(SelectObject, AWholeMatchWinsOverACutNeighbourAndACutOneAloneIsTaken) {
  const ObjectSelection s = select_object({cut(330, 60), whole(300, 0, 50, 50, 4)}, near_mm(300, 20, 60));
  ASSERT_TRUE(s.object) << s.why;
  EXPECT_FALSE(s.object->cut_by_border());
  const ObjectSelection c = select_object({cut(330, 60)}, near_mm(300, 20, 60));
  ASSERT_TRUE(c.object) << c.why;
  EXPECT_TRUE(c.object->cut_by_border());
  EXPECT_FALSE(select_object({cut(330, 60), cut(300, -20)}, near_mm(300, 20, 60)).object);
}

TEST(ParseXyMm, ReadsTwoNumbersAndRejectsTheRest) {
  const Eigen::Vector2d p = parse_xy_mm("250;-90.5", "near");
  EXPECT_NEAR(p.x(), 0.25, 1e-12);
  EXPECT_NEAR(p.y(), -0.0905, 1e-12);
  for (const char* bad : {"", "250", "250;", ";3", "a;b", "1;2;3"}) {
    EXPECT_THROW(parse_xy_mm(bad, "near"), std::invalid_argument) << bad;
  }
}

/// The scene: the camera straight above a can, the intended cuboid 78 mm off.
SkillHarness can_under_the_camera() {
  return SkillHarness(kScene, {{"cuboid", {0.28, 0.075, 0.2}}, {"can", {0.30, 0.0, 0.0}}});
}

TEST(CoarseReachSelection, ReachesTheIntendedObjectWhenAnotherIsNearerTheImageCentre) {
  SkillHarness h = can_under_the_camera();
  h.load("<CoarseReach look_from=\"300;0;250;0\" near=\"280;75\" near_radius_mm=\"40\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  const auto pose = h.get<geometry::Pose2>("object_pose");
  EXPECT_LT(m_to_mm((pose.position() - h.object_pose(0).position()).norm()), 3.0) << "the cuboid, not the can";
  const geometry::Pose4 ee = h.robot().end_effector_pose();
  EXPECT_LT(m_to_mm((Eigen::Vector2d(ee.x_m, ee.y_m) - h.object_pose(0).position()).norm()), 3.0);
  EXPECT_EQ(h.get<ObjectSize>("object_size").faces, 4);
}

TEST(CoarseReachSelection, FailsNamingTheAmbiguityWhenBothMatch) {
  SkillHarness h = can_under_the_camera();
  h.load("<CoarseReach look_from=\"300;0;250;0\" near=\"290;40\" near_radius_mm=\"100\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  std::printf("[ reason   ] %s\n", h.context().last_failure.c_str());
  EXPECT_NE(h.context().last_failure.find("ambiguous: 2 objects"), std::string::npos) << h.context().last_failure;
}

TEST(CoarseReachSelection, WithoutNearTwoObjectsInViewAreAmbiguous) {
  SkillHarness h = can_under_the_camera();
  h.load("<CoarseReach look_from=\"300;0;250;0\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(h.context().last_failure.find("ambiguous"), std::string::npos) << h.context().last_failure;
  EXPECT_NE(h.context().last_failure.find("anywhere in view"), std::string::npos) << h.context().last_failure;
}

TEST(CoarseReachLearnedSelection, ReachesTheIntendedObjectWhenAnotherIsNearerTheImageCentre) {
  SkillHarness h = can_under_the_camera();
  h.load("<CoarseReach vision=\"learned\" look_from=\"300;0;250;0\" near=\"280;75\" near_radius_mm=\"40\"/>");
  const NodeStatus status = h.run();
  if (status == NodeStatus::kFailure) {
    // Allowed only when it names why it could not tell the objects apart; never the can.
    EXPECT_NE(h.context().last_failure.find("ambiguous"), std::string::npos) << h.context().last_failure;
    return;
  }
  ASSERT_EQ(status, NodeStatus::kSuccess);
  const auto pose = h.get<geometry::Pose2>("object_pose");
  EXPECT_LT(m_to_mm((pose.position() - h.object_pose(0).position()).norm()), 3.0) << "the cuboid, not the can";
  EXPECT_EQ(h.get<ObjectSize>("object_size").faces, 4);
}

TEST(CoarseReachLearnedSelection, FailsNamingTheAmbiguityWhenBothMatch) {
  SkillHarness h = can_under_the_camera();
  h.load("<CoarseReach vision=\"learned\" look_from=\"300;0;250;0\" near=\"290;40\" near_radius_mm=\"100\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(h.context().last_failure.find("ambiguous: 2 objects"), std::string::npos) << h.context().last_failure;
}

TEST(CoarseReachLearnedSelection, WithoutNearTwoObjectsInViewAreAmbiguous) {
  SkillHarness h = can_under_the_camera();
  h.load("<CoarseReach vision=\"learned\" look_from=\"300;0;250;0\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(h.context().last_failure.find("anywhere in view"), std::string::npos) << h.context().last_failure;
}

TEST(KeepOnlyObject, PaintsOtherObjectsWithTheTableColour) {
  cv::Mat image(40, 80, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::rectangle(image, {5, 5}, {20, 20}, cv::Scalar(30, 30, 160), cv::FILLED);
  cv::rectangle(image, {50, 10}, {70, 30}, cv::Scalar(160, 30, 30), cv::FILLED);
  const cv::Mat mask = perception::segment_objects(image);
  const std::vector<perception::Blob> blobs = perception::find_blobs(mask);
  ASSERT_EQ(blobs.size(), 2u);
  const perception::Blob& right = blobs[0].centroid_px.x > 40 ? blobs[0] : blobs[1];
  const cv::Mat out = keep_only_object(image, mask, right);
  EXPECT_EQ(out.at<cv::Vec3b>(12, 12), cv::Vec3b(200, 200, 200));  // the left object is gone
  EXPECT_EQ(out.at<cv::Vec3b>(20, 60), cv::Vec3b(160, 30, 30));    // the kept one stays
  EXPECT_EQ(perception::find_blobs(perception::segment_objects(out)).size(), 1u);
}

TEST(RelocaliseSelection, FailsWhenNoObjectIsNearItsLookAt) {
  SkillHarness h = can_under_the_camera();
  h.set("object_estimate", "220;-80;0");
  h.set("object_size", "50;50;50;4");
  h.load("<Relocalise look_at=\"{object_estimate}\" height_mm=\"250\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  EXPECT_NE(h.context().last_failure.find("no object within 50 mm of (220, -80) mm"), std::string::npos)
      << h.context().last_failure;
}

}  // namespace
}  // namespace c2f::nodes::testing

// CoarseReach on an object its first view cuts at the image border (issue 7): the skill moves the
// camera above the part in view and looks again, a bounded number of times, and fails naming the
// moves when that cannot help. Checked against the ground truth, which the skill never sees.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "geometry/camera_model.hpp"
#include "geometry/units.hpp"
#include "nodes/vision.hpp"
#include "skill_harness.hpp"

namespace c2f::nodes::testing {
namespace {

using bt::NodeStatus;
using geometry::deg_to_rad;
using geometry::m_to_mm;
using geometry::mm_to_m;

TEST(VisiblePartCentre, OfADiscCutByTheBorderLiesInsideItAndBringsItWhollyIntoView) {
  // push_single.xml's camera from the arm's home: 60 deg across 256 px, looking down from 250 mm.
  robot::CameraCalibration camera;
  camera.intrinsics = geometry::PinholeIntrinsics::from_fov(256, 256, deg_to_rad(60));
  camera.X_FlangeCamera = geometry::downward_camera_mount(Eigen::Vector3d::Zero());
  const geometry::Pose4 X_TableFlange{0.30, 0.0, 0.25, 0.0};
  // A jar's top (radius 35 mm, 60 mm high) 120 mm in front: the view is 110 mm wide either side.
  const double top_m = 0.06, radius_m = 0.035;
  const Eigen::Vector3d centre_T(0.42, 0.0, top_m);
  const Eigen::Isometry3d X_CameraTable = perception::camera_pose(camera, X_TableFlange).inverse();
  const auto centre_px = geometry::project(camera.intrinsics, X_CameraTable * centre_T);
  const auto rim_px =
      geometry::project(camera.intrinsics, X_CameraTable * (centre_T + Eigen::Vector3d(0, radius_m, 0)));
  ASSERT_TRUE(centre_px && rim_px);
  cv::Mat mask = cv::Mat::zeros(256, 256, CV_8UC1);
  cv::circle(mask,
             cv::Point(static_cast<int>(std::lround(centre_px->x())), static_cast<int>(std::lround(centre_px->y()))),
             static_cast<int>(std::lround((*rim_px - *centre_px).norm())), cv::Scalar(255), cv::FILLED);
  const auto blob = perception::select_blob(mask);
  ASSERT_TRUE(blob);
  ASSERT_TRUE(blob->touches_border);

  const auto p = visible_part_centre(*blob, camera, X_TableFlange, top_m);
  ASSERT_TRUE(p);
  const Eigen::Vector2d c = centre_T.head<2>();
  EXPECT_LT((*p - c).norm(), radius_m) << "inside the disc";
  EXPECT_GT(p->x(), X_TableFlange.x_m) << "beyond the image centre, toward the cut";
  EXPECT_LT(p->x(), c.x()) << "short of the disc's centre, on the side in view";
  // From above it (same height) the whole disc is in view, with margin.
  const double half_view_m = (X_TableFlange.z_m - top_m) * std::tan(deg_to_rad(30));
  EXPECT_LT((c - *p).norm() + radius_m, half_view_m - 0.01);
}

/// The home pose of push_single.xml, where the experiments' CoarseReach first looks from.
constexpr const char* kHome = "300;0;250;0";

struct CutCase {
  const char* object;
  double x_mm, y_mm, theta_deg;
};

class CoarseReachCutByTheBorder : public ::testing::TestWithParam<CutCase> {};

TEST_P(CoarseReachCutByTheBorder, MovesToSeeItWholeAndLocalisesIt) {
  const CutCase& c = GetParam();
  SkillHarness h(kScene, {mm_to_m(c.x_mm), mm_to_m(c.y_mm), deg_to_rad(c.theta_deg)}, 1, c.object);
  const sim::ObjectSpec& spec = h.robot().world().object_spec(0);
  // The premise: from the first view the object is cut by the image border.
  ASSERT_TRUE(h.robot().reset_end_effector({0.30, 0.0, 0.25, 0.0}));
  std::string why;
  std::optional<Eigen::Vector2d> cut_part_centre;
  ASSERT_FALSE(observe_object(h.robot(), spec.height_m, &why, nullptr, &cut_part_centre));
  ASSERT_TRUE(cut_part_centre) << why;

  h.load(std::string("<CoarseReach look_from=\"") + kHome + "\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kSuccess) << h.context().last_failure;
  const auto pose = h.get<geometry::Pose2>("object_pose");
  const auto size = h.get<ObjectSize>("object_size");
  const double position_error_mm = m_to_mm((h.object_pose().position() - pose.position()).norm());
  std::printf("[ measured ] %s at %.0f;%.0f mm: position error %.2f mm, top %.2f mm (catalogue %.1f)\n", c.object,
              c.x_mm, c.y_mm, position_error_mm, m_to_mm(size.height_m), m_to_mm(spec.height_m));
  // The usual coarse error (skills_test: 3 mm; the coarse experiment averages far less).
  EXPECT_LT(position_error_mm, 2.0);
  EXPECT_NEAR(m_to_mm(size.height_m), m_to_mm(spec.height_m), 5.0);
  // The camera (on the flange) ends straight above the object.
  const geometry::Pose4 ee = h.robot().end_effector_pose();
  EXPECT_LT(m_to_mm((h.object_pose().position() - Eigen::Vector2d(ee.x_m, ee.y_m)).norm()), 3.0);
}

// The glass jar where the real-set experiment's right start put it (y -74.8 mm), a step further
// out, and a box cut at the other side and turned.
INSTANTIATE_TEST_SUITE_P(Starts, CoarseReachCutByTheBorder,
                         ::testing::Values(CutCase{"glass_jar", 265.4, -74.8, 18.9}, CutCase{"glass_jar", 270, 100, 0},
                                           CutCase{"cuboid", 280, 120, 30}),
                         [](const auto& info) {
                           return std::string(info.param.object) + "_" + std::to_string(info.index);
                         });

TEST(CoarseReachCutByTheBorderFails, WhenTheMoveToSeeItWholeIsOutsideTheWorkspace) {
  // The jar (435..505 mm in x) is cut at x = 480 mm on its top from 370 mm; the part in view is
  // centred beyond the arm's reach (radius <= 440 mm). From here the table's far edge (520 mm)
  // is out of view.
  SkillHarness h(kScene, {0.47, 0.0, 0.0}, 1, "glass_jar");
  h.load("<CoarseReach look_from=\"370;0;250;0\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  std::printf("[ reason   ] %s\n", h.context().last_failure.c_str());
  EXPECT_NE(h.context().last_failure.find("cut by the camera image border"), std::string::npos)
      << h.context().last_failure;
  EXPECT_NE(h.context().last_failure.find("move 1 of 3 to see it whole"), std::string::npos)
      << h.context().last_failure;
  EXPECT_NE(h.context().last_failure.find("outside the workspace"), std::string::npos) << h.context().last_failure;
}

TEST(CoarseReachCutByTheBorderFails, AfterThreeMovesWhenTheObjectFillsTheView) {
  // From 115 mm the long box (90 x 45 mm, top at 45 mm) is longer than the view is wide (81 mm on
  // its top): every view is cut, wherever the camera moves, so the skill gives up after its bounded
  // number of moves. Turned by 90 deg the tactile dome (40 mm ahead, 50 mm below the flange) clears
  // the box's side.
  SkillHarness h(kScene, {0.27, 0.0, 0.0}, 1, "long_box");
  h.load("<CoarseReach look_from=\"270;0;115;90\" bottleneck_height_mm=\"100\"/>");
  ASSERT_EQ(h.run(), NodeStatus::kFailure);
  std::printf("[ reason   ] %s\n", h.context().last_failure.c_str());
  EXPECT_NE(h.context().last_failure.find("cut by the camera image border after 3 moves"), std::string::npos)
      << h.context().last_failure;
}

}  // namespace
}  // namespace c2f::nodes::testing

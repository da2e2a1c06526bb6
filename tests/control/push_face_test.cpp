#include "control/push_face.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/sensor_move.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::deg_to_rad;
using c2f::geometry::kPi;
using c2f::geometry::wrap_angle;

TEST(PushFace, DirectionTowardTheTarget) {
  EXPECT_NEAR(initial_push_direction_rad({0, 0}, {0.2, 0.1}), std::atan2(0.1, 0.2), 1e-12);
  EXPECT_NEAR(initial_push_direction_rad({0.1, 0}, {-0.1, 0}), kPi, 1e-12);
}

TEST(PushFace, ThePapersFaceForATableAlignedRectangle) {
  // The face most opposed to the direction to the target is the paper's: the side facing away
  // from the target along the axis where the distance to it is larger.
  const c2f::geometry::Pose2 object{0.0, 0.0, 0.0};
  EXPECT_EQ(choose_push_face(object, {0.05, 0.05}, initial_push_direction_rad({0, 0}, {0.2, 0.1})).index, 2);
  EXPECT_EQ(choose_push_face(object, {0.05, 0.05}, initial_push_direction_rad({0, 0}, {-0.2, 0.1})).index, 0);
  EXPECT_EQ(choose_push_face(object, {0.05, 0.05}, initial_push_direction_rad({0, 0}, {0.05, 0.1})).index, 3);
  EXPECT_EQ(choose_push_face(object, {0.05, 0.05}, initial_push_direction_rad({0, 0}, {0.05, -0.1})).index, 1);
}

TEST(PushFace, AnOctagonIsPushedOnTheFaceTowardTheTarget) {
  const PushFace f =
      choose_push_face({0.27, 0.07, 0}, {0.0554, 0.0554, 8}, initial_push_direction_rad({0.27, 0.07}, {0.38, 0.0}));
  EXPECT_NEAR(wrap_angle(f.outward_normal_rad - deg_to_rad(135)), 0, 1e-12);
}

TEST(PushFace, FaceAwayFromTheTargetInEachQuadrant) {
  const c2f::geometry::Pose2 object{0.3, 0.0, 0.0};
  const Footprint size{0.06, 0.04};
  struct Case {
    Eigen::Vector2d target;
    int face;
  };
  // Target far in +x → push the -x face (index 2), and so on.
  for (const Case& c : {Case{{0.5, 0.05}, 2}, Case{{0.1, -0.05}, 0}, Case{{0.32, 0.2}, 3}, Case{{0.28, -0.2}, 1}}) {
    const PushFace f = choose_push_face(object, size, initial_push_direction_rad(object.position(), c.target));
    EXPECT_EQ(f.index, c.face) << c.target.transpose();
  }
}

TEST(PushFace, RotatedObjectPicksTheMostOpposedNormal) {
  const c2f::geometry::Pose2 object{0, 0, deg_to_rad(30)};
  const PushFace f = choose_push_face(object, {0.08, 0.04}, 0.0);
  EXPECT_EQ(f.index, 2);
  EXPECT_NEAR(f.outward_normal_rad, wrap_angle(deg_to_rad(210)), 1e-12);
  EXPECT_NEAR(f.half_extent_m, 0.04, 1e-12);
  EXPECT_NEAR(f.half_width_m, 0.02, 1e-12);
  EXPECT_NEAR(f.centre_m.x(), -0.04 * std::cos(deg_to_rad(30)), 1e-12);
  const PushFace g = choose_push_face(object, {0.08, 0.04}, deg_to_rad(100));
  EXPECT_EQ(g.index, 3);
  EXPECT_NEAR(g.half_extent_m, 0.02, 1e-12);
}

TEST(PushFace, RejectsNonPositiveSize) {
  EXPECT_THROW(choose_push_face({0, 0, 0}, {0.0, 0.04}, 0.0), std::invalid_argument);
}

TEST(PushFace, PlanPutsTheDomeTipOnTheFace) {
  PushPlanParams params;
  params.sensor_height_m = 0.02;
  params.safe_height_m = 0.15;
  params.standoff_m = 0.01;
  params.dome_radius_m = 0.02;
  params.p_FlangeSensor_m = {0.05, 0.0, -0.06};
  const c2f::geometry::Pose4 now{0.25, 0.1, 0.08, 0.0};
  const c2f::geometry::Pose2 object{0.3, 0.0, deg_to_rad(10)};
  const PushPlan plan =
      plan_push(now, object, {0.05, 0.05}, initial_push_direction_rad(object.position(), {0.3, 0.2}), params);
  // Target in +y: push the face whose normal is nearest -y, heading nearest +y.
  EXPECT_EQ(plan.face.index, 3);
  EXPECT_NEAR(plan.heading_rad, deg_to_rad(100), 1e-12);
  const Eigen::Vector2d heading{std::cos(plan.heading_rad), std::sin(plan.heading_rad)};
  const c2f::geometry::Pose2 dome = sensor_pose(plan.contact_pose, params.p_FlangeSensor_m.head<2>());
  const Eigen::Vector2d tip = dome.position() + params.dome_radius_m * heading;
  EXPECT_NEAR((tip - plan.face.centre_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR(plan.contact_pose.z_m, 0.08, 1e-12);  // dome centre at 20 mm
  const c2f::geometry::Pose2 pre = sensor_pose(plan.pre_contact_pose, params.p_FlangeSensor_m.head<2>());
  EXPECT_NEAR((dome.position() - pre.position()).norm(), 0.01, 1e-12);

  ASSERT_EQ(plan.waypoints.size(), 3u);
  EXPECT_NEAR(plan.waypoints[0].x_m, now.x_m, 1e-12);
  EXPECT_NEAR(plan.waypoints[0].z_m, 0.15, 1e-12);
  EXPECT_NEAR(plan.waypoints[1].x_m, plan.pre_contact_pose.x_m, 1e-12);
  EXPECT_NEAR(plan.waypoints[1].z_m, 0.15, 1e-12);
  EXPECT_EQ(plan.waypoints[2], plan.pre_contact_pose);
}

TEST(PushFace, PreContactDomeIsOutsideTheObject) {
  // Whatever the face, the dome's nearest point is `standoff` outside the face plane.
  PushPlanParams params;
  const c2f::geometry::Pose2 object{0.0, 0.0, deg_to_rad(-35)};
  for (double dir = -kPi; dir < kPi; dir += 0.4) {
    const PushPlan plan = plan_push({0, 0, 0.1, 0}, object, {0.06, 0.03}, dir, params);
    const Eigen::Vector2d n{std::cos(plan.face.outward_normal_rad), std::sin(plan.face.outward_normal_rad)};
    const Eigen::Vector2d dome = sensor_pose(plan.pre_contact_pose, params.p_FlangeSensor_m.head<2>()).position();
    EXPECT_NEAR(n.dot(dome - plan.face.centre_m), params.dome_radius_m + params.standoff_m, 1e-12);
  }
}

TEST(PushFace, HeadingStaysNearTheCurrentWrist) {
  // From r = 100 deg, pushing along 180 deg turns the wrist to +180, not to -180.
  const PushPlan plan = plan_push({0, 0, 0.1, deg_to_rad(100)}, {0.2, 0, 0}, {0.04, 0.04}, kPi, {});
  EXPECT_NEAR(plan.heading_rad, kPi, 1e-12);
}

TEST(PushFace, FallBackDirectionsStillAdvanceTowardTheTarget) {
  // A square at 0 deg with the target ahead-left: +x first (the paper's face), then +y; never a
  // face that pushes away from the target.
  const std::vector<double> d = push_directions_toward({0.27, 0.0, 0.0}, {0.05, 0.05}, {0.38, 0.05});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(wrap_angle(d[0]), 0.0, 1e-12);
  EXPECT_NEAR(wrap_angle(d[1] - kPi / 2), 0.0, 1e-12);
  // Round: straight at the target first, then 30 and 60 deg either side.
  const std::vector<double> round = push_directions_toward({0.27, 0.0, 0.0}, {0.07, 0.07, 0}, {0.38, 0.0});
  ASSERT_EQ(round.size(), 5u);
  EXPECT_NEAR(round[0], 0.0, 1e-12);
  EXPECT_NEAR(round[1], deg_to_rad(30), 1e-12);
  EXPECT_NEAR(round[4], deg_to_rad(-60), 1e-12);
}

TEST(PushFace, HeadingStaysWithinTheWristRange) {
  // At r = 170 deg, pushing along -170 deg is 20 deg away through 180: r would be 190 deg, past
  // the MG400's limit; the plan turns the wrist back through 0 instead.
  const PushPlan plan = plan_push({0.3, 0, 0.1, deg_to_rad(170)}, {0.3, 0.0, 0}, {0.05, 0.05}, deg_to_rad(-170), {});
  EXPECT_LE(std::abs(plan.heading_rad), kPi + 1e-12);
}

#include "perception/localisation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/units.hpp"
#include "synthetic.hpp"

using namespace c2f::perception;
using c2f::geometry::deg_to_rad;
using c2f::geometry::kPi;
using c2f::geometry::Pose2;
using c2f::geometry::Pose4;

TEST(Localisation, PixelToPlaneInvertsProjection) {
  const auto camera = synth::test_camera();
  const Pose4 ee{0.3, -0.1, 0.25, 0.4};
  const Eigen::Isometry3d X_TC = camera_pose(camera, ee);
  const Eigen::Vector3d p_T{0.31, -0.12, 0.03};
  const auto uv = c2f::geometry::project(camera.intrinsics, X_TC.inverse() * p_T);
  ASSERT_TRUE(uv);
  const auto back = pixel_to_plane(camera, X_TC, *uv, 0.03);
  ASSERT_TRUE(back);
  EXPECT_NEAR((*back - p_T).norm(), 0.0, 1e-9);
  EXPECT_FALSE(pixel_to_plane(camera, X_TC, *uv, 0.3).has_value());  // plane above the camera
}

TEST(Localisation, ImageAxesFollowTheFlange) {
  // An object in front of the flange (+x) appears right of centre; to its left (+y), above.
  const auto camera = synth::test_camera();
  const Pose4 ee{0.0, 0.0, 0.2, 0.0};
  const auto right = select_blob(segment_objects(synth::render_box_top(camera, ee, {0.03, 0.0, 0.0}, 0.02, 0.02, 0.0)));
  const auto up = select_blob(segment_objects(synth::render_box_top(camera, ee, {0.0, 0.03, 0.0}, 0.02, 0.02, 0.0)));
  ASSERT_TRUE(right && up);
  EXPECT_GT(right->centroid_px.x, 140);
  EXPECT_LT(up->centroid_px.y, 116);
}

TEST(Localisation, RecoversPoseAndSizeOfABoxTop) {
  const auto camera = synth::test_camera();
  for (double yaw_deg : {0.0, 17.0, 44.0, -63.0, 89.0}) {
    for (double ee_r_deg : {0.0, 30.0}) {
      const double top = 0.04;
      const Pose4 ee{0.30, 0.05, top + 0.07, deg_to_rad(ee_r_deg)};
      const Pose2 object{0.302, 0.047, deg_to_rad(yaw_deg)};
      const cv::Mat image = synth::render_box_top(camera, ee, object, 0.05, 0.03, top);
      const auto blob = select_blob(segment_objects(image));
      ASSERT_TRUE(blob);
      const ObjectObservation obs = locate_object(*blob, camera, ee, top);
      EXPECT_NEAR(obs.pose.x_m, object.x_m, 3e-4) << yaw_deg;
      EXPECT_NEAR(obs.pose.y_m, object.y_m, 3e-4) << yaw_deg;
      EXPECT_NEAR(obs.length_m, 0.05, 5e-4) << yaw_deg;
      EXPECT_NEAR(obs.width_m, 0.03, 5e-4) << yaw_deg;
      EXPECT_NEAR(*c2f::geometry::symmetric_angle_error(obs.pose.theta_rad, object.theta_rad, kPi), 0.0,
                  deg_to_rad(0.8))
          << yaw_deg;
    }
  }
}

TEST(Localisation, TopHeightFromApparentSizeDuringDescent) {
  const auto camera = synth::test_camera();
  const double top = 0.035;
  std::vector<ApparentSize> views;
  for (double z : {0.30, 0.25, 0.20, 0.15, 0.11}) {
    const Pose4 ee{0.0, 0.0, z, 0.0};
    const auto blob = select_blob(segment_objects(synth::render_box_top(camera, ee, {0.0, 0.0, 0.3}, 0.05, 0.05, top)));
    ASSERT_TRUE(blob);
    views.push_back({z, std::sqrt(blob->area_px)});
  }
  const auto h = estimate_top_height_m(views);
  ASSERT_TRUE(h);
  EXPECT_NEAR(*h, top, 0.003);
  EXPECT_FALSE(estimate_top_height_m({views[0]}).has_value());
  EXPECT_FALSE(estimate_top_height_m({views[0], views[0]}).has_value());
}

TEST(Localisation, OrientationModuloSymmetry) {
  EXPECT_NEAR(*orientation_modulo_symmetry(deg_to_rad(100), kPi), deg_to_rad(-80), 1e-12);
  EXPECT_NEAR(*orientation_modulo_symmetry(deg_to_rad(50), 2 * kPi / 6), deg_to_rad(-10), 1e-12);
  EXPECT_NEAR(*orientation_modulo_symmetry(deg_to_rad(40), kPi / 4), deg_to_rad(-5), 1e-12);
  EXPECT_FALSE(orientation_modulo_symmetry(1.0, std::nullopt).has_value());
}

TEST(Localisation, RectangleDirectionFollowsTheCentroid) {
  // Centroid at the rectangle's centre: the long side's direction, modulo 180°.
  EXPECT_NEAR(rectangle_direction_rad(deg_to_rad(100), {0, 0}), deg_to_rad(-80), 1e-12);
  // Rectangle centre on the -90° side of the centroid for an axis along +x: the centroid is on
  // the +90° side, no flip; the other way round, a half turn.
  EXPECT_NEAR(rectangle_direction_rad(0.0, {0, -0.003}), 0.0, 1e-12);
  EXPECT_NEAR(rectangle_direction_rad(0.0, {0, 0.003}), kPi, 1e-12);
  EXPECT_NEAR(rectangle_direction_rad(0.0, {0, 0.0002}), 0.0, 1e-12);  // below the threshold
}

TEST(Localisation, PentagonOrientationModuloItsSymmetry) {
  // A regular pentagon's rectangle repeats every 36°; with the centroid's side, every 72°.
  const auto camera = synth::test_camera();
  std::vector<Eigen::Vector2d> pentagon;
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * kPi * k / 5;
    pentagon.emplace_back(0.032 * std::cos(a), 0.032 * std::sin(a));
  }
  std::vector<double> estimates;
  for (double yaw_deg : {0.0, 36.0}) {
    const Pose4 ee{0.3, 0.0, 0.14, 0.0};
    const Pose2 object{0.3, 0.0, deg_to_rad(yaw_deg + 5)};
    const auto blob = select_blob(segment_objects(synth::render_polygon_top(camera, ee, object, pentagon, 0.048)));
    ASSERT_TRUE(blob);
    estimates.push_back(locate_object(*blob, camera, ee, 0.048).pose.theta_rad);
  }
  // The two poses differ by 36°: half the pentagon's period, so they must not look the same.
  const double difference = *c2f::geometry::symmetric_angle_error(estimates[1], estimates[0], 2 * kPi / 5);
  EXPECT_NEAR(std::abs(difference), deg_to_rad(36), deg_to_rad(1.0));
}

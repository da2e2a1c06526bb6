#include "geometry/camera_model.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::geometry;

TEST(CameraModel, SixtyDegreeFovFocalLength) {
  const auto K = PinholeIntrinsics::from_fov(256, 256, deg_to_rad(60));
  EXPECT_NEAR(K.fx_px, 128.0 / std::tan(deg_to_rad(30)), 1e-9);
  EXPECT_DOUBLE_EQ(K.cx_px, 128.0);
}

TEST(CameraModel, ProjectUnprojectRoundTrip) {
  const auto K = PinholeIntrinsics::from_fov(256, 256, deg_to_rad(60));
  const Eigen::Vector3d p{0.02, -0.01, 0.3};
  const auto uv = project(K, p);
  ASSERT_TRUE(uv.has_value());
  const Eigen::Vector3d back = unproject(K, *uv, 0.3);
  EXPECT_NEAR((back - p).norm(), 0, 1e-12);
  EXPECT_FALSE(project(K, {0, 0, -1}).has_value());
}

TEST(CameraModel, DownwardMountLooksDown) {
  const Eigen::Isometry3d X_FC = downward_camera_mount({0.05, 0, 0});
  const Eigen::Vector3d axis_F = X_FC.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(axis_F.z(), -1.0, 1e-12);
}

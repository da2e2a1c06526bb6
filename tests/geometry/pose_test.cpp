#include "geometry/pose.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::geometry;

TEST(Pose2, ComposeWithInverseIsIdentity) {
  const Pose2 X_AB{0.1, -0.2, deg_to_rad(30)};
  const Pose2 I = compose(X_AB, inverse(X_AB));
  EXPECT_NEAR(I.x_m, 0, 1e-12);
  EXPECT_NEAR(I.y_m, 0, 1e-12);
  EXPECT_NEAR(I.theta_rad, 0, 1e-12);
}

TEST(Pose2, TransformRotatesThenTranslates) {
  const Pose2 X_AB{1.0, 2.0, kPi / 2};
  const Eigen::Vector2d p = transform(X_AB, {1.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
}

TEST(Pose4, IsometryRotatesAboutZ) {
  const Eigen::Isometry3d X = to_isometry({0.1, 0.2, 0.3, kPi / 2});
  const Eigen::Vector3d p = X * Eigen::Vector3d{1, 0, 0};
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.y(), 1.2, 1e-12);
  EXPECT_NEAR(p.z(), 0.3, 1e-12);
}

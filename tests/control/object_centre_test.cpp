#include "control/object_centre.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::kPi;

TEST(ObjectCentre, SquareContactIsHalfExtentBehindTheFace) {
  // Dome centre at the origin heading +x, R = 20 mm, 2 mm deep: face at x = 18 mm.
  const Eigen::Vector2d c = estimate_object_centre({0, 0, 0}, 0.02, 0.002, 0.0, 0.025, 0);
  EXPECT_NEAR(c.x(), 0.043, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
}

TEST(ObjectCentre, FollowsTheSensorHeading) {
  const Eigen::Vector2d c = estimate_object_centre({0.1, 0.2, kPi / 2}, 0.02, 0.0, 0.0, 0.03, 0);
  EXPECT_NEAR(c.x(), 0.1, 1e-12);
  EXPECT_NEAR(c.y(), 0.25, 1e-12);
}

TEST(ObjectCentre, TiltedFaceUsesItsNormal) {
  // A plane with inward normal at alpha; the tactile depth along x_S is (R - d) / cos(alpha)
  // where d is the plane's distance from the dome centre.
  const double R = 0.02, alpha = 0.3, plane_distance = 0.0185, half = 0.02;
  const double depth_along_x = (R - plane_distance) / std::cos(alpha);
  const Eigen::Vector2d contact = estimate_contact_point({0, 0, 0}, R, depth_along_x, alpha);
  EXPECT_NEAR(contact.norm(), plane_distance, 1e-12);
  EXPECT_NEAR(std::atan2(contact.y(), contact.x()), alpha, 1e-12);
  const Eigen::Vector2d c = estimate_object_centre({0, 0, 0}, R, depth_along_x, alpha, half, 0);
  EXPECT_NEAR(c.norm(), plane_distance + half, 1e-12);
}

TEST(ObjectCentre, ContactOffsetAlongTheFace) {
  // Sensor heading +x, touching 8 mm left of the face's centre: the centre is 8 mm to the right.
  const Eigen::Vector2d c = estimate_object_centre({0, 0, 0}, 0.02, 0.0, 0.0, 0.025, 0.008);
  EXPECT_NEAR(c.x(), 0.045, 1e-12);
  EXPECT_NEAR(c.y(), -0.008, 1e-12);
  // And back: the offset that explains a given centre.
  EXPECT_NEAR(contact_offset_for_centre({0, 0, 0}, 0.02, 0.0, 0.0, 0.025, c), 0.008, 1e-12);
  const c2f::geometry::Pose2 turned{0.3, 0.1, 1.0};
  const Eigen::Vector2d d = estimate_object_centre(turned, 0.02, 0.001, 0.1, 0.03, -0.004);
  EXPECT_NEAR(contact_offset_for_centre(turned, 0.02, 0.001, 0.1, 0.03, d), -0.004, 1e-12);
}

#include "geometry/angles.hpp"

#include <gtest/gtest.h>

#include "geometry/units.hpp"

using namespace c2f::geometry;

TEST(Angles, WrapAngleIntoHalfOpenRange) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(deg_to_rad(370)), deg_to_rad(10), 1e-12);
  EXPECT_NEAR(wrap_angle(deg_to_rad(-190)), deg_to_rad(170), 1e-12);
}

TEST(Angles, SymmetricErrorUsesThePeriod) {
  const double hexagon = 2 * kPi / 6;
  EXPECT_NEAR(*symmetric_angle_error(deg_to_rad(62), 0, hexagon), deg_to_rad(2), 1e-12);
  EXPECT_NEAR(*symmetric_angle_error(deg_to_rad(178), 0, kPi), deg_to_rad(-2), 1e-12);
  EXPECT_FALSE(symmetric_angle_error(1.0, 0.0, std::nullopt).has_value());
}

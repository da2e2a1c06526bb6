#include "perception/round_outline.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace c2f::perception;

namespace {

constexpr double kFocal_px = 221.7;

/// The silhouette diameter (px) of a sphere of radius r on the table, camera above its centre.
double sphere_diameter_px(double r_m, double camera_height_m) {
  const double d = camera_height_m - r_m;
  return 2 * kFocal_px * r_m / std::sqrt(d * d - r_m * r_m);
}

/// The diameter (px) of a disc of radius r at height h.
double disc_diameter_px(double r_m, double h_m, double camera_height_m) {
  return 2 * kFocal_px * r_m / (camera_height_m - h_m);
}

}  // namespace

TEST(RoundOutline, SphereRadiusFromOneViewInvertsTheTangentCone) {
  for (double r : {0.02, 0.038, 0.06}) {
    for (double z : {0.15, 0.25, 0.4}) {
      const double t = sphere_diameter_px(r, z) / 2 / kFocal_px;
      EXPECT_NEAR(sphere_radius_from_view_m(z, t), r, 1e-12) << r << " " << z;
    }
  }
}

TEST(RoundOutline, TwoViewsOfASphereAgree) {
  const double r = 0.038;
  const auto fit =
      sphere_on_table_radius_m({{0.16, sphere_diameter_px(r, 0.16)}, {0.21, sphere_diameter_px(r, 0.21)}}, kFocal_px);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(*fit, r, 1e-9);
  // 0.3 % of size noise in one view still agrees.
  EXPECT_TRUE(
      sphere_on_table_radius_m({{0.16, 1.003 * sphere_diameter_px(r, 0.16)}, {0.21, sphere_diameter_px(r, 0.21)}},
                               kFocal_px));
}

TEST(RoundOutline, ACylindersTopIsNotASphere) {
  // The catalogue's can (radius 33 mm, height 58 mm) and glass jar (35 mm, 60 mm).
  for (auto [r, h] : {std::pair{0.033, 0.058}, std::pair{0.035, 0.060}}) {
    const double z1 = h + 0.09, z2 = z1 + 0.05;
    EXPECT_FALSE(
        sphere_on_table_radius_m({{z1, disc_diameter_px(r, h, z1)}, {z2, disc_diameter_px(r, h, z2)}}, kFocal_px))
        << r;
  }
}

TEST(RoundOutline, TooFewOrBadViews) {
  EXPECT_FALSE(sphere_on_table_radius_m({{0.16, 100}}, kFocal_px));
  EXPECT_FALSE(sphere_on_table_radius_m({{0.16, 100}, {0.1605, 99.5}}, kFocal_px));  // heights < 1 mm apart
  EXPECT_FALSE(sphere_on_table_radius_m({{0.16, 100}, {0.21, 0}}, kFocal_px));
  EXPECT_FALSE(sphere_on_table_radius_m({{0.16, 100}, {0.21, 80}}, 0.0));
}

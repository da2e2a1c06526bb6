#include "control/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/push_face.hpp"
#include "geometry/angles.hpp"
#include "geometry/units.hpp"

using namespace c2f::control;
using c2f::geometry::deg_to_rad;
using c2f::geometry::kPi;
using c2f::geometry::wrap_angle;

TEST(Footprint, NormalsEveryFaceFromTheOrientation) {
  const std::vector<double> hexagon = face_normals_rad({0.06, 0.052, 6}, deg_to_rad(10));
  ASSERT_EQ(hexagon.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(wrap_angle(hexagon[k] - deg_to_rad(10 + 60 * k)), 0, 1e-12);
  EXPECT_EQ(face_normals_rad({0.05, 0.05, 4}, 0).size(), 4u);
  EXPECT_TRUE(face_normals_rad({0.07, 0.07, 0}, 0).empty());
}

TEST(Footprint, DistanceToTheFace) {
  // Rectangle 80 x 40 at 90 deg: its length lies along table y.
  const Footprint box{0.08, 0.04, 4};
  EXPECT_NEAR(centre_to_face_m(box, kPi / 2, kPi / 2), 0.04, 1e-12);
  EXPECT_NEAR(centre_to_face_m(box, kPi / 2, 0), 0.02, 1e-12);
  EXPECT_NEAR(face_half_width_m(box, kPi / 2, 0), 0.04, 1e-12);
  // Hexagon of circumradius 30 mm: short side 2 a = 51.96 mm, faces 30 mm wide.
  const double a = 0.03 * std::cos(kPi / 6);
  const Footprint hexagon{0.06, 2 * a, 6};
  EXPECT_NEAR(centre_to_face_m(hexagon, 0, deg_to_rad(60)), a, 1e-12);
  EXPECT_NEAR(face_half_width_m(hexagon, 0, deg_to_rad(60)), 0.015, 1e-12);
  // Pentagon of circumradius R: short side R (1 + cos 36 deg), apothem R cos 36 deg.
  const double R = 0.03;
  const Footprint pentagon{2 * R * std::sin(deg_to_rad(72)), R * (1 + std::cos(kPi / 5)), 5};
  EXPECT_NEAR(centre_to_face_m(pentagon, 0, 0), R * std::cos(kPi / 5), 1e-12);
  // Round: the radius in every direction, a point contact.
  EXPECT_NEAR(centre_to_face_m({0.07, 0.07, 0}, 0, 1.234), 0.035, 1e-12);
  EXPECT_EQ(face_half_width_m({0.07, 0.07, 0}, 0, 1.234), 0);
}

TEST(Footprint, Validity) {
  EXPECT_TRUE(is_valid({0.05, 0.05, 4}));
  EXPECT_TRUE(is_valid({0.05, 0.05, 0}));
  EXPECT_FALSE(is_valid({0.05, 0.05, 2}));
  EXPECT_FALSE(is_valid({0.0, 0.05, 4}));
}

TEST(Footprint, OctagonSeenAt45DegIsStillPushedSquare) {
  // An octagon's bounding square is the same at 0 and 45 deg; with its eight faces the push
  // along +x meets a face square-on either way (a rectangle model would pick a corner).
  for (double theta_deg : {0.0, 45.0, 22.5 + 45.0}) {
    const PushFace f = choose_push_face({0.3, 0, deg_to_rad(theta_deg)}, {0.0554, 0.0554, 8}, 0.0);
    const double off = std::abs(wrap_angle(f.outward_normal_rad - kPi));
    EXPECT_LE(off, deg_to_rad(22.5) + 1e-9) << theta_deg;
    if (std::fmod(theta_deg, 45.0) == 0) {
      EXPECT_NEAR(off, 0, 1e-9) << theta_deg;
    }
  }
}

TEST(Footprint, RoundObjectIsPushedStraightThroughItsCentre) {
  const PushFace f = choose_push_face({0.3, 0.1, 0}, {0.07, 0.07, 0}, deg_to_rad(30));
  EXPECT_EQ(f.index, -1);
  EXPECT_NEAR(wrap_angle(f.outward_normal_rad - deg_to_rad(210)), 0, 1e-12);
  EXPECT_NEAR((f.centre_m - Eigen::Vector2d{0.3 - 0.035 * std::cos(deg_to_rad(30)), 0.1 - 0.035 * 0.5}).norm(), 0,
              1e-12);
}

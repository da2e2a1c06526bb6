#include "perception/outline_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/units.hpp"

using namespace c2f::perception;
using c2f::geometry::deg_to_rad;
using c2f::geometry::kPi;

namespace {

/// A regular polygon's outline as pixel points along its edges (as a contour runs), radius
/// `r_px` about (128, 128), first vertex at `phase_rad`.
std::vector<cv::Point> polygon_outline(int sides, double r_px, double phase_rad) {
  std::vector<cv::Point> pts;
  for (int k = 0; k < sides; ++k) {
    const double a0 = phase_rad + 2 * kPi * k / sides, a1 = phase_rad + 2 * kPi * (k + 1) / sides;
    for (int i = 0; i < 20; ++i) {
      const double t = i / 20.0;
      pts.emplace_back(static_cast<int>(std::lround(128 + r_px * ((1 - t) * std::cos(a0) + t * std::cos(a1)))),
                       static_cast<int>(std::lround(128 + r_px * ((1 - t) * std::sin(a0) + t * std::sin(a1)))));
    }
  }
  return pts;
}

}  // namespace

TEST(OutlinePolygon, CountsTheSidesOfRegularPolygons) {
  for (int sides : {3, 4, 5, 6, 8, 10, 12}) {
    for (double phase_deg : {0.0, 11.0, 27.0}) {
      EXPECT_EQ(count_faces(polygon_outline(sides, 80, deg_to_rad(phase_deg))), sides)
          << sides << " sides, phase " << phase_deg;
    }
  }
}

TEST(OutlinePolygon, RoundOutlinesHaveNoFaces) {
  EXPECT_EQ(count_faces(polygon_outline(200, 80, 0.0)), 0);  // a circle
  EXPECT_EQ(count_faces(polygon_outline(16, 80, 0.0)), 0);   // more sides than kMaxFaces
  EXPECT_EQ(count_faces({}), 0);
  EXPECT_EQ(count_faces({{1, 1}, {5, 5}}), 0);
  EXPECT_EQ(count_faces({{1, 1}, {5, 5}, {9, 9}}), 0);  // collinear: no area
}

TEST(OutlinePolygon, ARectangleHasFourFacesWhateverItsAspect) {
  const std::vector<cv::Point> long_box{{40, 90}, {216, 90}, {216, 170}, {40, 170}};
  EXPECT_EQ(count_faces(long_box), 4);
}

TEST(OutlinePolygon, FaceNormalFromTheRectangleDirection) {
  // Multiples of 4 and round outlines keep the long side.
  EXPECT_NEAR(face_normal_direction_rad(4, 0.3), 0.3, 1e-12);
  EXPECT_NEAR(face_normal_direction_rad(8, -0.7), -0.7, 1e-12);
  EXPECT_NEAR(face_normal_direction_rad(0, 1.2), 1.2, 1e-12);
  // Hexagon, pentagon, triangle: the short side, toward the centroid's (+90°) side.
  EXPECT_NEAR(face_normal_direction_rad(6, 0.0), kPi / 2, 1e-12);
  EXPECT_NEAR(face_normal_direction_rad(5, deg_to_rad(-90)), 0.0, 1e-12);
  EXPECT_NEAR(face_normal_direction_rad(3, deg_to_rad(120)), deg_to_rad(-150), 1e-12);
}

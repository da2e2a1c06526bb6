#include "sim/flat_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/catalogue.hpp"
#include "test_paths.hpp"

namespace c2f::sim {
namespace {

std::vector<Eigen::Vector2d> regular(int sides, double radius_m) {
  std::vector<Eigen::Vector2d> fp;
  for (int k = 0; k < sides; ++k) {
    const double a = M_PI / sides + 2 * M_PI * k / sides;
    fp.emplace_back(radius_m * std::cos(a), radius_m * std::sin(a));
  }
  return fp;
}

TEST(FlatSupport, RegularEvenPolygonsKeepAlternateVertices) {
  EXPECT_EQ(flat_support_vertices(regular(6, 0.03)), (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(flat_support_vertices(regular(8, 0.03)), (std::vector<int>{0, 2, 4, 6}));
  const Catalogue c = load_catalogue(test::source_path("sim/objects.xml"));
  EXPECT_EQ(flat_support_vertices(c.find("hexagon")->footprint_m).size(), 3u);
  EXPECT_EQ(flat_support_vertices(c.find("octagon")->footprint_m).size(), 4u);
}

TEST(FlatSupport, OtherFootprintsKeepEveryVertex) {
  EXPECT_TRUE(flat_support_vertices(regular(4, 0.03)).empty());  // two diagonal vertices cannot stand
  EXPECT_TRUE(flat_support_vertices(regular(5, 0.03)).empty());  // odd: no alternate subset
  const Catalogue c = load_catalogue(test::source_path("sim/objects.xml"));
  EXPECT_TRUE(flat_support_vertices(c.find("wedge")->footprint_m).empty());
  // A hexagon with unequal radii (stretched along x) has an unequal friction torque per vertex.
  std::vector<Eigen::Vector2d> stretched = regular(6, 0.03);
  for (auto& v : stretched) v.x() *= 1.2;
  EXPECT_TRUE(flat_support_vertices(stretched).empty());
  // On a circle, but the even vertices bunched to one side: their mean is off the centre.
  std::vector<Eigen::Vector2d> bunched;
  for (double deg : {0.0, 60.0, 80.0, 180.0, 200.0, 300.0})
    bunched.emplace_back(0.03 * std::cos(deg * M_PI / 180), 0.03 * std::sin(deg * M_PI / 180));
  EXPECT_TRUE(flat_support_vertices(bunched).empty());
}

TEST(FlatSupport, InradiusAboutOrigin) {
  EXPECT_NEAR(inradius_about_origin(regular(6, 0.03)), 0.03 * std::cos(M_PI / 6), 1e-15);
  // The triangle of a hexagon's alternate vertices: half the circumradius.
  EXPECT_NEAR(inradius_about_origin({regular(6, 0.03)[0], regular(6, 0.03)[2], regular(6, 0.03)[4]}), 0.015, 1e-15);
  EXPECT_LT(inradius_about_origin({{0.01, 0.01}, {0.02, 0.01}, {0.02, 0.02}}), 0);  // origin outside
}

TEST(FlatSupport, BottomVerticesOnlyWhenAllAreTheContactsInOrder) {
  const std::vector<Eigen::Vector2d> fp = regular(6, 0.03);
  const double hz = 0.025;
  Eigen::Isometry3d X_TB = Eigen::Isometry3d::Identity();
  X_TB.translation() = Eigen::Vector3d(0.27, -0.01, hz - 0.0002);
  X_TB.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3d> bottom;
  for (const auto& v : fp) bottom.push_back(X_TB * Eigen::Vector3d(v.x(), v.y(), -hz));
  EXPECT_TRUE(are_bottom_vertices(fp, hz, X_TB, bottom));
  // One vertex lifted off (five contacts), the order changed, or a top vertex in the set.
  EXPECT_FALSE(are_bottom_vertices(fp, hz, X_TB, std::span(bottom.data(), 5)));
  std::vector<Eigen::Vector3d> swapped = bottom;
  std::swap(swapped[1], swapped[2]);
  EXPECT_FALSE(are_bottom_vertices(fp, hz, X_TB, swapped));
  std::vector<Eigen::Vector3d> with_top = bottom;
  with_top[5] = X_TB * Eigen::Vector3d(fp[5].x(), fp[5].y(), hz);
  EXPECT_FALSE(are_bottom_vertices(fp, hz, X_TB, with_top));
}

}  // namespace
}  // namespace c2f::sim

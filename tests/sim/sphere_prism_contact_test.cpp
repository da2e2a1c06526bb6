#include "sim/sphere_prism_contact.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "sim/world.hpp"

namespace c2f::sim {
namespace {

constexpr double kR = 0.03, kHz = 0.025, kDome = 0.02;

std::vector<Eigen::Vector2d> hexagon() {
  std::vector<Eigen::Vector2d> fp;
  for (int k = 0; k < 6; ++k) {
    const double a = M_PI / 6 + M_PI / 3 * k;
    fp.emplace_back(kR * std::cos(a), kR * std::sin(a));
  }
  return fp;
}

TEST(SpherePrismContact, SideFace) {
  const double apothem = kR * std::cos(M_PI / 6);
  const auto c = sphere_prism_contact(hexagon(), kHz, {apothem + kDome - 0.001, 0, -0.005}, kDome);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth_m, 0.001, 1e-15);
  EXPECT_NEAR((c->normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((c->position_m - Eigen::Vector3d(apothem - 0.0005, 0, -0.005)).norm(), 0, 1e-15);
}

TEST(SpherePrismContact, VerticalEdgeAndTopRim) {
  // Beyond the vertex at 30 deg along its radius: the nearest point is the vertical edge.
  const Eigen::Vector2d v = hexagon()[0];
  const Eigen::Vector2d out = v.normalized();
  Eigen::Vector3d centre;
  centre << v + out * (kDome - 0.002), 0.01;
  auto c = sphere_prism_contact(hexagon(), kHz, centre, kDome);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth_m, 0.002, 1e-15);
  EXPECT_NEAR((c->normal - Eigen::Vector3d(-out.x(), -out.y(), 0)).norm(), 0, 1e-14);
  // Above the top face's rim at 45 deg: the nearest point is the top edge.
  const double apothem = kR * std::cos(M_PI / 6);
  const double d = kDome - 0.003;
  c = sphere_prism_contact(hexagon(), kHz, {apothem + d / std::sqrt(2), 0, kHz + d / std::sqrt(2)}, kDome);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth_m, 0.003, 1e-15);
  EXPECT_NEAR((c->normal - Eigen::Vector3d(-1, 0, -1).normalized()).norm(), 0, 1e-14);
}

TEST(SpherePrismContact, ApartOrTouchingIsNoContact) {
  const double apothem = kR * std::cos(M_PI / 6);
  EXPECT_FALSE(sphere_prism_contact(hexagon(), kHz, {apothem + kDome + 1e-6, 0, 0}, kDome).has_value());
  EXPECT_FALSE(sphere_prism_contact(hexagon(), kHz, {0.01, 0, kHz + kDome + 1e-9}, kDome).has_value());
}

TEST(SpherePrismContact, CentreInsideLeavesThroughTheNearestFace) {
  const double apothem = kR * std::cos(M_PI / 6);
  const auto c = sphere_prism_contact(hexagon(), kHz, {apothem - 0.004, 0.001, 0}, kDome);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth_m, kDome + 0.004, 1e-15);
  EXPECT_NEAR((c->normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-14);
}

/// ODE's own answer for the same pair (libccd MPR on a convex geom built like World's).
std::optional<SpherePrismContact> ode_contact(const std::vector<Eigen::Vector2d>& fp, const Eigen::Vector3d& centre) {
  std::vector<double> planes{0, 0, 1, kHz, 0, 0, -1, kHz}, points;
  std::vector<unsigned> polygons;
  const unsigned n = static_cast<unsigned>(fp.size());
  for (const auto& v : fp) points.insert(points.end(), {v.x(), v.y(), -kHz});
  for (const auto& v : fp) points.insert(points.end(), {v.x(), v.y(), kHz});
  polygons.push_back(n);
  for (unsigned k = 0; k < n; ++k) polygons.push_back(n + k);
  polygons.push_back(n);
  for (unsigned k = n; k-- > 0;) polygons.push_back(k);
  for (unsigned k = 0; k < n; ++k) {
    const Eigen::Vector2d e = (fp[(k + 1) % n] - fp[k]).normalized();
    const Eigen::Vector2d u(e.y(), -e.x());
    planes.insert(planes.end(), {u.x(), u.y(), 0, u.dot(fp[k])});
    polygons.insert(polygons.end(), {4u, k, (k + 1) % n, n + (k + 1) % n, n + k});
  }
  dGeomID prism = dCreateConvex(nullptr, planes.data(), n + 2, points.data(), 2 * n, polygons.data());
  dGeomID sphere = dCreateSphere(nullptr, kDome);
  dGeomSetPosition(sphere, centre.x(), centre.y(), centre.z());
  dContactGeom g;
  const int hits = dCollide(prism, sphere, 1, &g, sizeof g);
  dGeomDestroy(prism);
  dGeomDestroy(sphere);
  if (hits == 0) return std::nullopt;
  return SpherePrismContact{{g.pos[0], g.pos[1], g.pos[2]}, {g.normal[0], g.normal[1], g.normal[2]}, g.depth};
}

/// Dome centres around the hexagon at push heights, indenting it by up to 3 mm, `face_deg` (the
/// direction's angle from the nearest face's normal) in [lo, hi).
std::vector<Eigen::Vector3d> dome_centres(double lo_deg, double hi_deg) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), indent(0.0002, 0.003), z(-0.01, 0.01);
  std::vector<Eigen::Vector3d> centres;
  while (centres.size() < 200) {
    const double a = angle(rng);
    const double face = std::abs(std::remainder(a, M_PI / 3)) * 180 / M_PI;
    const double depth = indent(rng), h = z(rng);
    if (face < lo_deg || face >= hi_deg) continue;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d surface = dir * kR * std::cos(M_PI / 6) / std::cos(std::remainder(a, M_PI / 3));
    centres.emplace_back(surface.x() + dir.x() * (kDome - depth), surface.y() + dir.y() * (kDome - depth), h);
  }
  return centres;
}

TEST(SpherePrismContact, IsTheExactNearestPoint) {
  // Everywhere around, edges included: the point the contact is measured from lies on the
  // prism, (radius - depth) from the centre along the normal, and the plane through it normal
  // to the normal supports the prism (q is the nearest point of a convex set iff it does).
  std::vector<Eigen::Vector3d> vertices;
  for (const auto& v : hexagon())
    for (double z : {-kHz, kHz}) vertices.emplace_back(v.x(), v.y(), z);
  for (const Eigen::Vector3d& centre : dome_centres(0, 30)) {
    const auto c = sphere_prism_contact(hexagon(), kHz, centre, kDome);
    ASSERT_TRUE(c.has_value());
    const Eigen::Vector3d q = c->position_m - c->normal * (c->depth_m / 2);
    EXPECT_NEAR((q - centre).norm(), kDome - c->depth_m, 1e-12);
    EXPECT_NEAR((q - centre).normalized().dot(c->normal), 1, 1e-12);
    for (const Eigen::Vector3d& v : vertices) EXPECT_GE(c->normal.dot(v - q), -1e-12);
  }
}

TEST(SpherePrismContact, AgreesWithOdesMprOnTheMiddleOfAFace) {
  // Within 15 deg of a face's centre line ODE's MPR finds the same contact; nearer the vertical
  // edges its normal is up to ~0.33 rad away from the nearest-point normal of the test above.
  ensure_ode_initialised();
  double worst_depth = 0, worst_normal = 0;
  for (const Eigen::Vector3d& centre : dome_centres(0, 15)) {
    const auto mine = sphere_prism_contact(hexagon(), kHz, centre, kDome);
    const auto ode = ode_contact(hexagon(), centre);
    ASSERT_TRUE(mine.has_value());
    ASSERT_TRUE(ode.has_value());
    worst_depth = std::max(worst_depth, std::abs(mine->depth_m - ode->depth_m));
    worst_normal = std::max(worst_normal, std::acos(std::clamp(mine->normal.dot(ode->normal), -1.0, 1.0)));
  }
  EXPECT_LT(worst_depth, 1e-6) << "metres";
  EXPECT_LT(worst_normal, 1e-3) << "radians";
  std::printf("worst depth difference %.3g m, normal %.3g rad\n", worst_depth, worst_normal);
}

}  // namespace
}  // namespace c2f::sim

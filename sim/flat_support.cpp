#include "sim/flat_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c2f::sim {

double inradius_about_origin(const std::vector<Eigen::Vector2d>& polygon_m) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon_m.size(); ++i) {
    const Eigen::Vector2d& p = polygon_m[i];
    const Eigen::Vector2d& q = polygon_m[(i + 1) % polygon_m.size()];
    const Eigen::Vector2d e = (q - p).normalized();
    // The outward normal of a counter-clockwise edge is n = (e.y, -e.x); the origin is n.p inside.
    d = std::min(d, e.y() * p.x() - e.x() * p.y());
  }
  return d;
}

bool are_bottom_vertices(const std::vector<Eigen::Vector2d>& footprint_m, double half_height_m,
                         const Eigen::Isometry3d& X_TB, std::span<const Eigen::Vector3d> points_T, double tol_m) {
  if (points_T.size() != footprint_m.size()) return false;
  const Eigen::Isometry3d X_BT = X_TB.inverse();
  for (std::size_t i = 0; i < points_T.size(); ++i) {
    const Eigen::Vector3d p_B = X_BT * points_T[i];
    const Eigen::Vector3d v_B(footprint_m[i].x(), footprint_m[i].y(), -half_height_m);
    if ((p_B - v_B).cwiseAbs().maxCoeff() > tol_m) return false;
  }
  return true;
}

std::vector<int> flat_support_vertices(const std::vector<Eigen::Vector2d>& footprint_m) {
  const std::size_t n = footprint_m.size();
  if (n % 2 != 0 || n < 6) return {};
  double r_max = 0, r_min = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& v : footprint_m) {
    r_max = std::max(r_max, v.norm());
    r_min = std::min(r_min, v.norm());
  }
  const double tol = 1e-9 * r_max;
  if (r_max - r_min > tol) return {};
  std::vector<int> subset;
  std::vector<Eigen::Vector2d> support;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < n; k += 2) {
    subset.push_back(static_cast<int>(k));
    support.push_back(footprint_m[k]);
    mean += footprint_m[k];
  }
  mean /= static_cast<double>(support.size());
  if (mean.norm() > tol) return {};
  if (inradius_about_origin(support) < 0.5 * inradius_about_origin(footprint_m)) return {};
  return subset;
}

}  // namespace c2f::sim

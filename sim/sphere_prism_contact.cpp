#include "sim/sphere_prism_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c2f::sim {

std::optional<SpherePrismContact> sphere_prism_contact(const std::vector<Eigen::Vector2d>& footprint_m,
                                                       double half_height_m, const Eigen::Vector3d& p_B_m,
                                                       double radius_m) {
  const Eigen::Vector2d p = p_B_m.head<2>();
  const std::size_t n = footprint_m.size();
  // Nearest point of the polygon to p, and the face the centre is least deep behind (for a
  // centre inside): side faces by their plane distance, top and bottom by |z|.
  bool inside_xy = true;
  double best_d2 = std::numeric_limits<double>::infinity();
  Eigen::Vector2d q_xy = p;
  double least_depth = half_height_m - std::abs(p_B_m.z());
  Eigen::Vector3d exit_normal(0, 0, p_B_m.z() >= 0 ? 1 : -1);  // outward normal of that face
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = footprint_m[i];
    const Eigen::Vector2d& b = footprint_m[(i + 1) % n];
    const Eigen::Vector2d e = b - a;
    const Eigen::Vector2d u = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward
    const double behind = u.dot(a - p);                                     // > 0: p is inside this edge's half-plane
    if (behind < 0) inside_xy = false;
    if (behind < least_depth) {
      least_depth = behind;
      exit_normal = Eigen::Vector3d(u.x(), u.y(), 0);
    }
    const double t = std::clamp(e.dot(p - a) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d c = a + t * e;
    const double d2 = (p - c).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      q_xy = c;
    }
  }
  if (inside_xy) q_xy = p;
  const Eigen::Vector3d q(q_xy.x(), q_xy.y(), std::clamp(p_B_m.z(), -half_height_m, half_height_m));
  const Eigen::Vector3d to_prism = q - p_B_m;
  const double dist = to_prism.norm();
  SpherePrismContact c;
  if (dist > 0) {  // the centre is outside the prism
    if (dist >= radius_m) return std::nullopt;
    c.normal = to_prism / dist;
    c.depth_m = radius_m - dist;
    c.position_m = q + c.normal * (c.depth_m / 2);
    return c;
  }
  // The centre is inside (or on the surface): push the prism off through the nearest face.
  c.normal = -exit_normal;
  c.depth_m = radius_m + least_depth;
  const Eigen::Vector3d on_face = p_B_m + exit_normal * least_depth;
  c.position_m = on_face + c.normal * (c.depth_m / 2);
  return c;
}

}  // namespace c2f::sim

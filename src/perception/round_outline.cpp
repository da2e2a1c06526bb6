#include "perception/round_outline.hpp"

#include <algorithm>
#include <cmath>

namespace c2f::perception {

double sphere_radius_from_view_m(double camera_height_m, double tan_half_angle) {
  const double t = tan_half_angle;
  return t * camera_height_m * (std::sqrt(1 + t * t) - t);
}

std::optional<double> sphere_on_table_radius_m(const std::vector<ApparentSize>& views, double focal_px,
                                               double agreement) {
  if (views.size() < 2 || !(focal_px > 0)) return std::nullopt;
  double min_r = INFINITY, max_r = 0, sum_r = 0;
  double min_z = INFINITY, max_z = -INFINITY;
  for (const ApparentSize& v : views) {
    if (!(v.size_px > 0) || !(v.camera_height_m > 0)) return std::nullopt;
    const double r = sphere_radius_from_view_m(v.camera_height_m, v.size_px / 2 / focal_px);
    min_r = std::min(min_r, r);
    max_r = std::max(max_r, r);
    sum_r += r;
    min_z = std::min(min_z, v.camera_height_m);
    max_z = std::max(max_z, v.camera_height_m);
  }
  if (max_z - min_z < 1e-3) return std::nullopt;
  const double mean_r = sum_r / static_cast<double>(views.size());
  if (max_r - min_r > agreement * mean_r) return std::nullopt;
  return mean_r;
}

}  // namespace c2f::perception

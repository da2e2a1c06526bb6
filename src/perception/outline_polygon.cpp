#include "perception/outline_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "geometry/angles.hpp"
#include "geometry/units.hpp"

namespace c2f::perception {

namespace {

/// Drops vertices where the closed polygon turns by less than `min_turn_rad` (repeated until
/// none is left), so a corner rounded by blur and morphology counts once.
std::vector<cv::Point2d> drop_flat_vertices(std::vector<cv::Point2d> poly, double min_turn_rad) {
  bool changed = true;
  while (changed && poly.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const cv::Point2d& prev = poly[(i + poly.size() - 1) % poly.size()];
      const cv::Point2d& next = poly[(i + 1) % poly.size()];
      const cv::Point2d a = poly[i] - prev, b = next - poly[i];
      const double turn = std::abs(std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y));
      if (turn < min_turn_rad) {
        poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  return poly;
}

double distance_to_segment(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
  const cv::Point2d ab = b - a;
  const double length2 = ab.dot(ab);
  const double t = length2 > 0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const cv::Point2d q = a + t * ab;
  return std::hypot(p.x - q.x, p.y - q.y);
}

/// Merges runs of vertices closer than `min_edge_px` into one (their mean), so a corner that
/// blur and morphology rounded over a few pixels counts once.
std::vector<cv::Point2d> merge_close_vertices(std::vector<cv::Point2d> poly, double min_edge_px) {
  bool changed = true;
  while (changed && poly.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const std::size_t j = (i + 1) % poly.size();
      if (std::hypot(poly[i].x - poly[j].x, poly[i].y - poly[j].y) < min_edge_px) {
        poly[i] = (poly[i] + poly[j]) / 2;
        poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(j));
        changed = true;
        break;
      }
    }
  }
  return poly;
}

}  // namespace

int count_faces(const std::vector<cv::Point>& contour) {
  if (contour.size() < 3) return 0;
  std::vector<cv::Point> hull;
  cv::convexHull(contour, hull);
  const double area = cv::contourArea(hull);
  if (hull.size() < 3 || !(area > 0)) return 0;
  // Round: the hull's nearest point to the centroid (on an edge, not only at a vertex) is
  // nearly as far as its farthest (a vertex).
  const cv::Moments m = cv::moments(hull);
  const cv::Point2d centroid{m.m10 / m.m00, m.m01 / m.m00};
  double min_r = INFINITY, max_r = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const cv::Point2d a(hull[i]), b(hull[(i + 1) % hull.size()]);
    max_r = std::max(max_r, std::hypot(a.x - centroid.x, a.y - centroid.y));
    min_r = std::min(min_r, distance_to_segment(centroid, a, b));
  }
  if (min_r >= kRoundRadialRatio * max_r) return 0;

  const double radius_px = std::sqrt(area / geometry::kPi);
  const double tolerance_px = std::max(kFaceFitMinTolerance_px, kFaceFitTolerance * radius_px);
  std::vector<cv::Point> fitted;
  cv::approxPolyDP(hull, fitted, tolerance_px, true);
  std::vector<cv::Point2d> poly(fitted.begin(), fitted.end());
  poly = merge_close_vertices(std::move(poly), kMinFaceLength * radius_px);
  poly = drop_flat_vertices(std::move(poly), geometry::deg_to_rad(kMinCornerTurn_deg));
  const int n = static_cast<int>(poly.size());
  return n >= 3 && n <= kMaxFaces ? n : 0;
}

double face_normal_direction_rad(int faces, double rectangle_direction_rad) {
  if (faces == 0 || faces % 4 == 0) return rectangle_direction_rad;
  return geometry::wrap_angle(rectangle_direction_rad + geometry::kPi / 2);
}

}  // namespace c2f::perception

#include "perception/localisation.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "geometry/units.hpp"
#include "perception/outline_polygon.hpp"

namespace c2f::perception {

Eigen::Isometry3d camera_pose(const robot::CameraCalibration& camera, const geometry::Pose4& X_TableFlange) {
  return geometry::to_isometry(X_TableFlange) * camera.X_FlangeCamera;
}

std::optional<Eigen::Vector3d> pixel_to_plane(const robot::CameraCalibration& camera,
                                              const Eigen::Isometry3d& X_TableCamera, const Eigen::Vector2d& uv,
                                              double plane_height_m) {
  const Eigen::Vector3d ray_T = X_TableCamera.linear() * geometry::unproject(camera.intrinsics, uv, 1.0);
  const Eigen::Vector3d origin_T = X_TableCamera.translation();
  if (std::abs(ray_T.z()) < 1e-12) return std::nullopt;
  const double t = (plane_height_m - origin_T.z()) / ray_T.z();
  if (!(t > 0)) return std::nullopt;
  return origin_T + t * ray_T;
}

ObjectObservation locate_object(const Blob& blob, const robot::CameraCalibration& camera,
                                const geometry::Pose4& X_TableFlange, double top_height_m, double pixel_growth_px) {
  cv::RotatedRect rect = blob.rect;
  rect.size.width += static_cast<float>(pixel_growth_px);
  rect.size.height += static_cast<float>(pixel_growth_px);
  std::array<cv::Point2f, 4> corners_px;
  rect.points(corners_px.data());

  const Eigen::Isometry3d X_TableCamera = camera_pose(camera, X_TableFlange);
  std::array<Eigen::Vector2d, 4> corners_T;
  for (int i = 0; i < 4; ++i) {
    const auto p = pixel_to_plane(camera, X_TableCamera, {corners_px[i].x, corners_px[i].y}, top_height_m);
    if (!p) {
      throw std::invalid_argument("locate_object: the camera is not above the object's top plane");
    }
    corners_T[i] = p->head<2>();
  }
  // The position is the region's centroid (the object's centre for a prism seen from above,
  // unlike the bounding rectangle's centre for an irregular footprint).
  const auto centroid_T = pixel_to_plane(camera, X_TableCamera, {blob.centroid_px.x, blob.centroid_px.y}, top_height_m);
  if (!centroid_T) {
    throw std::invalid_argument("locate_object: the camera is not above the object's top plane");
  }
  const Eigen::Vector2d centre = centroid_T->head<2>();
  // cv::RotatedRect::points lists the corners in order around the rectangle.
  const Eigen::Vector2d rect_centre_T = (corners_T[0] + corners_T[1] + corners_T[2] + corners_T[3]) / 4;
  const Eigen::Vector2d side_a = corners_T[1] - corners_T[0];
  const Eigen::Vector2d side_b = corners_T[2] - corners_T[1];
  const bool a_longer = side_a.norm() >= side_b.norm();
  const Eigen::Vector2d long_side = a_longer ? side_a : side_b;

  ObjectObservation obs;
  obs.length_m = long_side.norm();
  obs.width_m = (a_longer ? side_b : side_a).norm();
  obs.faces = count_faces(blob.contour);
  const double rectangle_rad =
      rectangle_direction_rad(std::atan2(long_side.y(), long_side.x()), rect_centre_T - centre);
  obs.pose = {centre.x(), centre.y(), face_normal_direction_rad(obs.faces, rectangle_rad)};
  return obs;
}

double rectangle_direction_rad(double long_side_rad, const Eigen::Vector2d& rect_centre_from_centroid) {
  const double theta = geometry::wrap_to_period(long_side_rad, geometry::kPi);
  const Eigen::Vector2d short_axis{-std::sin(theta), std::cos(theta)};
  const double offset = short_axis.dot(-rect_centre_from_centroid);  // centroid from rect centre
  if (offset < -kCentroidOffsetForDirection_m) return geometry::wrap_angle(theta + geometry::kPi);
  return theta;
}

std::optional<double> estimate_top_height_m(const std::vector<ApparentSize>& views) {
  if (views.size() < 2) return std::nullopt;
  double min_z = views.front().camera_height_m, max_z = min_z;
  double sz = 0, sy = 0, szz = 0, szy = 0;
  for (const ApparentSize& v : views) {
    if (!(v.size_px > 0)) return std::nullopt;
    const double y = 1.0 / v.size_px;
    sz += v.camera_height_m;
    sy += y;
    szz += v.camera_height_m * v.camera_height_m;
    szy += v.camera_height_m * y;
    min_z = std::min(min_z, v.camera_height_m);
    max_z = std::max(max_z, v.camera_height_m);
  }
  if (max_z - min_z < 1e-3) return std::nullopt;
  const double n = static_cast<double>(views.size());
  const double slope = (n * szy - sz * sy) / (n * szz - sz * sz);
  if (!(slope > 0)) return std::nullopt;
  const double intercept = (sy - slope * sz) / n;
  return -intercept / slope;
}

std::optional<double> orientation_modulo_symmetry(double theta_rad, geometry::SymmetryPeriod period) {
  if (!period) return std::nullopt;
  return geometry::wrap_to_period(theta_rad, *period);
}

}  // namespace c2f::perception

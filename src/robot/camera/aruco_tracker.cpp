#include "robot/camera/aruco_tracker.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

namespace c2f::robot::camera {
namespace {

/// Where the ray through normalised image point (xn, yn) meets the plane z_T = h.
std::optional<Eigen::Vector3d> intersect_plane(const Eigen::Isometry3d& X_TableCamera, double xn, double yn, double h) {
  const Eigen::Vector3d origin = X_TableCamera.translation();
  const Eigen::Vector3d direction = X_TableCamera.linear() * Eigen::Vector3d(xn, yn, 1.0);
  if (std::abs(direction.z()) < 1e-12) return std::nullopt;
  const double t = (h - origin.z()) / direction.z();
  if (t <= 0) return std::nullopt;
  return origin + t * direction;
}

}  // namespace

ArucoTracker::ArucoTracker(CameraFile camera, int dictionary)
    : camera_(std::move(camera)),
      dictionary_(cv::aruco::getPredefinedDictionary(dictionary)),
      parameters_(cv::aruco::DetectorParameters::create()) {
  // Contour refinement stays sub-pixel on small markers (~30 px), where SUBPIX with its default
  // window drifts by up to 2 px (measured on synthetic images).
  parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
}

std::map<int, MarkerObservation> ArucoTracker::detect(const cv::Mat& image) const {
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  cv::aruco::detectMarkers(image, dictionary_, corners, ids, parameters_);

  std::map<int, MarkerObservation> found;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::vector<cv::Point2f> normalised;
    cv::undistortPoints(corners[i], normalised, camera_.camera_matrix, camera_.distortion_coefficients);
    const auto it = top_height_m_.find(ids[i]);
    const double h = it != top_height_m_.end() ? it->second : default_top_height_m_;
    std::vector<Eigen::Vector3d> on_plane;
    for (const cv::Point2f& p : normalised) {
      if (auto hit = intersect_plane(camera_.transform, p.x, p.y, h)) on_plane.push_back(*hit);
    }
    if (on_plane.size() != 4) continue;
    const Eigen::Vector3d centre = (on_plane[0] + on_plane[1] + on_plane[2] + on_plane[3]) / 4.0;
    // Marker x axis: corner 0 (top-left) -> 1 (top-right); averaged with the bottom edge 3 -> 2.
    const Eigen::Vector3d x_axis = (on_plane[1] - on_plane[0]) + (on_plane[2] - on_plane[3]);
    double side = 0;
    for (int k = 0; k < 4; ++k) side += (on_plane[(k + 1) % 4] - on_plane[k]).norm() / 4.0;
    found[ids[i]] = MarkerObservation{ids[i], {centre.x(), centre.y(), std::atan2(x_axis.y(), x_axis.x())}, side};
  }
  return found;
}

}  // namespace c2f::robot::camera

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "geometry/angles.hpp"
#include "robot/camera/aruco_tracker.hpp"

namespace c2f::robot::camera {
namespace {

/// A fixed camera 0.6 m above the table point (0.3, 0), looking straight down; image right is
/// table +x, image down is table -y.
CameraFile overhead_camera() {
  CameraFile f;
  f.intrinsics = {640, 480, 600.0, 600.0, 320.0, 240.0};
  f.camera_matrix = (cv::Mat_<double>(3, 3) << 600, 0, 320, 0, 600, 240, 0, 0, 1);
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(1, 0, 0);
  R.col(1) = Eigen::Vector3d(0, -1, 0);
  R.col(2) = Eigen::Vector3d(0, 0, -1);
  f.transform.linear() = R;
  f.transform.translation() = Eigen::Vector3d(0.3, 0.0, 0.6);
  return f;
}

cv::Point2f project(const CameraFile& cam, const Eigen::Vector3d& p_T) {
  const Eigen::Vector3d p_C = cam.transform.inverse() * p_T;
  return {static_cast<float>(cam.intrinsics.fx_px * p_C.x() / p_C.z() + cam.intrinsics.cx_px),
          static_cast<float>(cam.intrinsics.fy_px * p_C.y() / p_C.z() + cam.intrinsics.cy_px)};
}

/// Draws marker `id` (side `side_m`, with a white quiet zone) lying on the plane z = h at
/// `pose` into `image`, by a homography from the marker bitmap to the projected corners.
void draw_marker(cv::Mat& image, const CameraFile& cam, int id, const geometry::Pose2& pose, double side_m, double h) {
  const int bits_px = 240, margin_px = 40;
  cv::Mat marker;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), id, bits_px, marker, 1);
  cv::Mat bitmap;
  cv::copyMakeBorder(marker, bitmap, margin_px, margin_px, margin_px, margin_px, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::cvtColor(bitmap, bitmap, cv::COLOR_GRAY2BGR);

  const double s = side_m / 2, c = std::cos(pose.theta_rad), n = std::sin(pose.theta_rad);
  const double scale = (bits_px + 2.0 * margin_px) / bits_px;  // the quiet zone around the marker
  std::vector<cv::Point2f> from, to;
  const double corners[4][2] = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};  // top-left, clockwise
  for (const auto& k : corners) {
    const double mx = k[0] * s * scale, my = k[1] * s * scale;
    to.push_back(project(cam, {pose.x_m + c * mx - n * my, pose.y_m + n * mx + c * my, h}));
  }
  const float w = static_cast<float>(bitmap.cols);
  // Pixel centres are at integer coordinates: the bitmap's outer edges lie half a pixel out.
  from = {{-0.5f, -0.5f}, {w - 0.5f, -0.5f}, {w - 0.5f, w - 0.5f}, {-0.5f, w - 0.5f}};
  const cv::Mat H = cv::getPerspectiveTransform(from, to);
  cv::Mat warped, mask;
  cv::warpPerspective(bitmap, warped, H, image.size(), cv::INTER_LINEAR);
  cv::warpPerspective(cv::Mat(bitmap.size(), CV_8UC1, cv::Scalar(255)), mask, H, image.size(), cv::INTER_NEAREST);
  warped.copyTo(image, mask);
}

TEST(ArucoTracker, RecoversPlanarPosesFromASyntheticImage) {
  const CameraFile cam = overhead_camera();
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(110, 120, 100));
  const geometry::Pose2 a{0.32, 0.03, 0.5236};
  const geometry::Pose2 b{0.22, -0.06, -1.2};
  draw_marker(image, cam, 3, a, 0.04, 0.05);
  draw_marker(image, cam, 7, b, 0.03, 0.02);

  ArucoTracker tracker(cam, cv::aruco::DICT_4X4_50);
  tracker.set_default_top_height(0.05);
  tracker.set_top_height(7, 0.02);
  const auto found = tracker.detect(image);
  ASSERT_EQ(found.size(), 2u);
  const MarkerObservation& m3 = found.at(3);
  EXPECT_NEAR(m3.pose.x_m, a.x_m, 1.0e-3);
  EXPECT_NEAR(m3.pose.y_m, a.y_m, 1.0e-3);
  EXPECT_NEAR(geometry::wrap_angle(m3.pose.theta_rad - a.theta_rad), 0.0, 0.02);
  EXPECT_NEAR(m3.side_m, 0.04, 1.0e-3);
  const MarkerObservation& m7 = found.at(7);
  EXPECT_NEAR(m7.pose.x_m, b.x_m, 1.0e-3);
  EXPECT_NEAR(m7.pose.y_m, b.y_m, 1.0e-3);
  EXPECT_NEAR(geometry::wrap_angle(m7.pose.theta_rad - b.theta_rad), 0.0, 0.02);
  EXPECT_NEAR(m7.side_m, 0.03, 1.0e-3);
}

TEST(ArucoTracker, WrongTopHeightShowsAsAScaleError) {
  // The height matters: back-projected onto the table instead of the top, the marker looks
  // larger and its centre moves away from the camera axis.
  const CameraFile cam = overhead_camera();
  cv::Mat image(480, 640, CV_8UC3, cv::Scalar(110, 120, 100));
  draw_marker(image, cam, 3, {0.36, 0.0, 0.0}, 0.04, 0.10);
  ArucoTracker tracker(cam, cv::aruco::DICT_4X4_50);
  const auto found = tracker.detect(image);
  ASSERT_EQ(found.count(3), 1u);
  EXPECT_NEAR(found.at(3).side_m, 0.04 * 0.6 / 0.5, 1.5e-3);
  EXPECT_NEAR(found.at(3).pose.x_m, 0.3 + 0.06 * 0.6 / 0.5, 1.5e-3);
}

TEST(ArucoTracker, EmptyImageFindsNothing) {
  ArucoTracker tracker(overhead_camera(), cv::aruco::DICT_4X4_50);
  EXPECT_TRUE(tracker.detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(128))).empty());
}

}  // namespace
}  // namespace c2f::robot::camera

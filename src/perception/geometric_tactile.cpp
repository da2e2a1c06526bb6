#include "perception/geometric_tactile.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace c2f::perception {

cv::Point2d tactile_pixel_yz(int row, int col, int n, double dome_radius_m) {
  const double pitch = 2.0 * dome_radius_m / n;
  return {dome_radius_m - (col + 0.5) * pitch, dome_radius_m - (row + 0.5) * pitch};
}

void check_tactile_image(const cv::Mat& tactile) {
  if (tactile.empty() || tactile.type() != CV_8UC1 || tactile.rows != tactile.cols || tactile.rows < 2) {
    throw std::invalid_argument("tactile image must be a non-empty square 8-bit single-channel image");
  }
}

bool has_contact(const cv::Mat& tactile, int threshold) {
  check_tactile_image(tactile);
  double max_value = 0;
  cv::minMaxLoc(tactile, nullptr, &max_value);
  return max_value > threshold;
}

ContactPose GeometricTactileEstimator::estimate(const cv::Mat& tactile, const robot::TactileCalibration& calib) {
  check_tactile_image(tactile);
  double max_value = 0;
  cv::Point peak;
  cv::minMaxLoc(tactile, nullptr, &max_value, nullptr, &peak);
  ContactPose pose;
  if (max_value <= threshold_) return pose;
  pose.in_contact = true;
  const double R = calib.dome_radius_m;
  const double per_level_m = calib.depth_full_scale_m / 255.0;
  pose.depth_m = max_value * per_level_m;

  const int n = tactile.rows;
  Eigen::MatrixXd A(n * n, 3);
  Eigen::VectorXd b(n * n);
  int rows = 0;
  for (int r = 0; r < n; ++r) {
    const uchar* line = tactile.ptr<uchar>(r);
    for (int c = 0; c < n; ++c) {
      if (line[c] <= threshold_ || line[c] >= 255) continue;
      const cv::Point2d yz = tactile_pixel_yz(r, c, n, R);
      const double rho2 = yz.x * yz.x + yz.y * yz.y;
      if (rho2 >= R * R) continue;
      A.row(rows) << 1.0, yz.x, yz.y;
      b(rows) = std::sqrt(R * R - rho2) - line[c] * per_level_m;
      ++rows;
    }
  }
  if (rows >= 6) {
    const Eigen::Vector3d coeffs = A.topRows(rows).colPivHouseholderQr().solve(b.head(rows));
    pose.angle_rad = std::atan(-coeffs(1));
  } else {
    const double y_peak = tactile_pixel_yz(peak.y, peak.x, n, R).x;
    pose.angle_rad = std::asin(std::clamp(y_peak / R, -1.0, 1.0));
  }
  return pose;
}

}  // namespace c2f::perception

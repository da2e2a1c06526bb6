#include "robot/camera/camera_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <opencv2/core/eigen.hpp>

namespace c2f::robot::camera {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& field, const std::string& what) {
  throw CalibrationError(fmt::format("{}: field '{}': {}", path, field, what));
}

cv::Mat read_matrix(const cv::FileStorage& fs, const std::string& path, const std::string& field, int rows, int cols,
                    bool required) {
  const cv::FileNode node = fs[field];
  if (node.empty()) {
    if (required) fail(path, field, "missing");
    return {};
  }
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    fail(path, field, "not a matrix (!!opencv-matrix with rows, cols, dt, data)");
  }
  if (m.empty()) fail(path, field, "not a matrix (!!opencv-matrix with rows, cols, dt, data)");
  if (rows > 0 && (m.rows != rows || m.cols != cols)) {
    fail(path, field, fmt::format("expected a {}x{} matrix, got {}x{}", rows, cols, m.rows, m.cols));
  }
  if (m.channels() != 1) fail(path, field, "expected a single-channel matrix");
  m.convertTo(m, CV_64F);
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      if (!std::isfinite(m.at<double>(r, c))) fail(path, field, fmt::format("element ({}, {}) is not finite", r, c));
    }
  }
  return m;
}

int read_positive_int(const cv::FileStorage& fs, const std::string& path, const std::string& field) {
  const cv::FileNode node = fs[field];
  if (node.empty()) fail(path, field, "missing");
  if (!node.isInt()) fail(path, field, "expected an integer");
  const int value = static_cast<int>(node);
  if (value <= 0) fail(path, field, fmt::format("must be > 0, got {}", value));
  return value;
}

}  // namespace

CameraFile load_camera_file(const std::string& path, const std::string& transform_field) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw CalibrationError(fmt::format("{}: cannot open", path));
  } catch (const cv::Exception& e) {
    throw CalibrationError(fmt::format("{}: not a readable OpenCV FileStorage file (YAML/XML/JSON): {}", path, e.msg));
  }
  CameraFile file;
  file.intrinsics.width_px = read_positive_int(fs, path, "image_width");
  file.intrinsics.height_px = read_positive_int(fs, path, "image_height");
  file.camera_matrix = read_matrix(fs, path, "camera_matrix", 3, 3, true);
  const cv::Mat& K = file.camera_matrix;
  if (!(K.at<double>(0, 0) > 0 && K.at<double>(1, 1) > 0)) fail(path, "camera_matrix", "fx and fy must be > 0");
  if (K.at<double>(0, 1) != 0 || K.at<double>(1, 0) != 0 || K.at<double>(2, 0) != 0 || K.at<double>(2, 1) != 0 ||
      K.at<double>(2, 2) != 1) {
    fail(path, "camera_matrix", "expected [fx 0 cx; 0 fy cy; 0 0 1]");
  }
  file.intrinsics.fx_px = K.at<double>(0, 0);
  file.intrinsics.fy_px = K.at<double>(1, 1);
  file.intrinsics.cx_px = K.at<double>(0, 2);
  file.intrinsics.cy_px = K.at<double>(1, 2);

  file.distortion_coefficients = read_matrix(fs, path, "distortion_coefficients", 0, 0, false);
  if (!file.distortion_coefficients.empty()) {
    const cv::Mat& d = file.distortion_coefficients;
    const int n = static_cast<int>(d.total());
    if ((d.rows != 1 && d.cols != 1) || !(n == 4 || n == 5 || n == 8 || n == 12 || n == 14)) {
      fail(path, "distortion_coefficients",
           fmt::format("expected 4, 5, 8, 12 or 14 coefficients in a row, got {}x{}", d.rows, d.cols));
    }
    file.distortion_coefficients = d.reshape(1, 1);
  }

  const cv::Mat T = read_matrix(fs, path, transform_field, 4, 4, true);
  Eigen::Matrix4d M;
  cv::cv2eigen(T, M);
  if (M.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) fail(path, transform_field, "the last row must be 0 0 0 1");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0) {
    fail(path, transform_field, "the upper-left 3x3 block is not a rotation");
  }
  file.transform.matrix() = M;
  return file;
}

void save_camera_file(const std::string& path, const CameraFile& file, const std::string& transform_field) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw CalibrationError(fmt::format("{}: cannot write", path));
  fs << "image_width" << file.intrinsics.width_px;
  fs << "image_height" << file.intrinsics.height_px;
  cv::Mat K = (cv::Mat_<double>(3, 3) << file.intrinsics.fx_px, 0, file.intrinsics.cx_px, 0, file.intrinsics.fy_px,
               file.intrinsics.cy_px, 0, 0, 1);
  fs << "camera_matrix" << K;
  if (!file.distortion_coefficients.empty()) fs << "distortion_coefficients" << file.distortion_coefficients;
  cv::Mat T;
  cv::eigen2cv(Eigen::Matrix4d(file.transform.matrix()), T);
  fs << transform_field << T;
}

}  // namespace c2f::robot::camera

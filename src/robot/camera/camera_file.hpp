#pragma once
// Camera calibration files (OpenCV FileStorage, YAML / XML / JSON):
//
//   image_width: 640            image_height: 480
//   camera_matrix: !!opencv-matrix 3x3 (fx 0 cx; 0 fy cy; 0 0 1), pixels
//   distortion_coefficients: !!opencv-matrix 1xN (OpenCV's k1 k2 p1 p2 [k3 ...]), optional
//   T_flange_camera: !!opencv-matrix 4x4, metres   (eye-in-hand camera: camera in the flange frame)
//   T_table_camera:  !!opencv-matrix 4x4, metres   (fixed ground-truth camera: camera in the table frame)
//
// The transform is X_AC in the project's convention: columns are the camera's axes (OpenCV
// camera frame: x right, y down, z optical axis) expressed in A, last column its origin.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>

#include "geometry/camera_model.hpp"

namespace c2f::robot::camera {

/// A bad calibration file; the message names the file and the field.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraFile {
  geometry::PinholeIntrinsics intrinsics;
  cv::Mat camera_matrix;            ///< 3x3 CV_64F
  cv::Mat distortion_coefficients;  ///< 1xN CV_64F, possibly empty
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
};

/// Reads `path`; `transform_field` is "T_flange_camera" or "T_table_camera". Throws
/// CalibrationError ("calib.yml: field 'camera_matrix': expected a 3x3 matrix").
CameraFile load_camera_file(const std::string& path, const std::string& transform_field);

/// Writes the same format (tests, and a template for the README).
void save_camera_file(const std::string& path, const CameraFile& file, const std::string& transform_field);

}  // namespace c2f::robot::camera

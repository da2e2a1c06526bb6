#pragma once
// The eye-in-hand camera of the real cell: a VideoSource and its calibration file
// (intrinsics, distortion, T_flange_camera). Frames are undistorted, so skills see the
// pinhole camera that camera_calibration() describes.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "robot/camera/camera_file.hpp"
#include "robot/camera/video_source.hpp"
#include "robot/robot.hpp"

namespace c2f::robot::camera {

class EyeInHandCamera {
 public:
  /// Throws SensorError (device) or CalibrationError (file, naming the field).
  EyeInHandCamera(const std::string& source_spec, const std::string& calibration_path);
  EyeInHandCamera(std::unique_ptr<VideoSource> source, CameraFile calibration, std::string calibration_path);

  /// A BGR 8-bit undistorted frame of the calibrated size. Throws SensorError if the frame size
  /// differs from the calibration's image_width x image_height.
  cv::Mat image();
  CameraCalibration calibration() const;

 private:
  std::unique_ptr<VideoSource> source_;
  CameraFile file_;
  std::string calibration_path_;
};

}  // namespace c2f::robot::camera

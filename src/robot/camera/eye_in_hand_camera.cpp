#include "robot/camera/eye_in_hand_camera.hpp"

#include <fmt/format.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace c2f::robot::camera {

EyeInHandCamera::EyeInHandCamera(const std::string& source_spec, const std::string& calibration_path)
    : EyeInHandCamera(std::make_unique<VideoSource>(source_spec), load_camera_file(calibration_path, "T_flange_camera"),
                      calibration_path) {}

EyeInHandCamera::EyeInHandCamera(std::unique_ptr<VideoSource> source, CameraFile calibration,
                                 std::string calibration_path)
    : source_(std::move(source)), file_(std::move(calibration)), calibration_path_(std::move(calibration_path)) {}

cv::Mat EyeInHandCamera::image() {
  cv::Mat frame = source_->read();
  if (frame.cols != file_.intrinsics.width_px || frame.rows != file_.intrinsics.height_px) {
    throw SensorError(fmt::format("camera '{}' delivers {}x{} frames but {} is calibrated for {}x{}", source_->spec(),
                                  frame.cols, frame.rows, calibration_path_, file_.intrinsics.width_px,
                                  file_.intrinsics.height_px));
  }
  if (frame.channels() == 1) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
  if (frame.channels() == 4) cv::cvtColor(frame, frame, cv::COLOR_BGRA2BGR);
  if (file_.distortion_coefficients.empty()) return frame;
  cv::Mat undistorted;
  cv::undistort(frame, undistorted, file_.camera_matrix, file_.distortion_coefficients);
  return undistorted;
}

CameraCalibration EyeInHandCamera::calibration() const { return {file_.intrinsics, file_.transform}; }

}  // namespace c2f::robot::camera

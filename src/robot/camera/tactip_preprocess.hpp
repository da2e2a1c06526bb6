#pragma once
// TacTip image preprocessing (as for Lloyd & Lepora's real pusher): crop to the sensor's
// pins, grey, threshold, resize to the model input.
#include <opencv2/core.hpp>
#include <string>

namespace c2f::robot::camera {

struct TactipPreprocess {
  /// Region of the camera frame holding the tactile pins; empty: the whole frame.
  cv::Rect crop_px;
  /// Adaptive (Gaussian) threshold block size, odd >= 3; 0: no threshold.
  int threshold_block_px = 11;
  /// Constant subtracted from the local mean (OpenCV adaptiveThreshold's C).
  double threshold_c = -30;
  /// Square output size: the model's input (64 by default, like the simulated sensor).
  int output_size_px = 64;

  /// Empty if usable with a `frame_size` frame; otherwise the reason naming the field.
  std::string validate(cv::Size frame_size) const;
};

/// Crop -> grey -> threshold -> resize (INTER_AREA). Returns CV_8UC1, output_size_px square.
/// Throws SensorError if the parameters do not fit the frame.
cv::Mat preprocess_tactip(const cv::Mat& frame, const TactipPreprocess& params);

}  // namespace c2f::robot::camera

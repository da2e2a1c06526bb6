#include "robot/camera/tactip_preprocess.hpp"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>

#include "robot/camera/video_source.hpp"

namespace c2f::robot::camera {

std::string TactipPreprocess::validate(cv::Size frame_size) const {
  if (crop_px.area() > 0 && (crop_px & cv::Rect(cv::Point(0, 0), frame_size)) != crop_px) {
    return fmt::format("crop {}x{}+{}+{} does not fit the {}x{} frame", crop_px.width, crop_px.height, crop_px.x,
                       crop_px.y, frame_size.width, frame_size.height);
  }
  if (threshold_block_px != 0 && (threshold_block_px < 3 || threshold_block_px % 2 == 0)) {
    return fmt::format("threshold block {} must be 0 (off) or odd and >= 3", threshold_block_px);
  }
  if (output_size_px < 8 || output_size_px > 1024) {
    return fmt::format("output size {} px must be in 8..1024", output_size_px);
  }
  return {};
}

cv::Mat preprocess_tactip(const cv::Mat& frame, const TactipPreprocess& params) {
  if (frame.empty() || frame.depth() != CV_8U) throw SensorError("TacTip frame is empty or not 8-bit");
  if (const std::string why = params.validate(frame.size()); !why.empty()) {
    throw SensorError("TacTip preprocessing: " + why);
  }
  cv::Mat roi = params.crop_px.area() > 0 ? frame(params.crop_px) : frame;
  cv::Mat grey;
  if (roi.channels() == 3) {
    cv::cvtColor(roi, grey, cv::COLOR_BGR2GRAY);
  } else if (roi.channels() == 4) {
    cv::cvtColor(roi, grey, cv::COLOR_BGRA2GRAY);
  } else {
    grey = roi.clone();
  }
  if (params.threshold_block_px != 0) {
    cv::adaptiveThreshold(grey, grey, 255, cv::ADAPTIVE_THRESH_GAUSSIAN_C, cv::THRESH_BINARY, params.threshold_block_px,
                          params.threshold_c);
  }
  cv::Mat out;
  cv::resize(grey, out, cv::Size(params.output_size_px, params.output_size_px), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace c2f::robot::camera

#include "robot/camera/video_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace c2f::robot::camera {

VideoSource::VideoSource(std::string spec) : spec_(std::move(spec)) {
  if (spec_.empty()) throw SensorError("camera source is empty (expected an index, a device path or a video file)");
  const bool is_index = spec_.size() <= 3 && std::all_of(spec_.begin(), spec_.end(), [](char c) {
                          return std::isdigit(static_cast<unsigned char>(c));
                        });
  const bool opened = is_index ? capture_.open(std::stoi(spec_)) : capture_.open(spec_);
  if (!opened || !capture_.isOpened()) {
    throw SensorError(fmt::format("cannot open camera '{}' ({})", spec_,
                                  is_index ? "no such device index" : "no such device or unreadable video file"));
  }
}

cv::Mat VideoSource::read() {
  cv::Mat frame;
  if (!capture_.read(frame) || frame.empty()) {
    throw SensorError(
        fmt::format("camera '{}' delivered no frame (device unplugged or end of the replay file)", spec_));
  }
  if (frame.depth() != CV_8U) throw SensorError(fmt::format("camera '{}' delivers non 8-bit frames", spec_));
  return frame;
}

}  // namespace c2f::robot::camera

#pragma once
// A camera stream through OpenCV VideoCapture: a device index ("0"), a device path
// ("/dev/video2") or a video file / image sequence for replay ("run.avi", "img_%03d.png").
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

namespace c2f::robot::camera {

/// A sensor could not deliver: no device, end of a replay file, unusable frame, no model.
class SensorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VideoSource {
 public:
  /// Opens `spec`; a string of digits is a device index. Throws SensorError naming the spec.
  explicit VideoSource(std::string spec);

  /// The next frame (BGR or grey as the device delivers it, 8-bit). Throws SensorError at the
  /// end of a replay file or when the device stops delivering.
  cv::Mat read();
  const std::string& spec() const { return spec_; }

 private:
  std::string spec_;
  cv::VideoCapture capture_;
};

}  // namespace c2f::robot::camera

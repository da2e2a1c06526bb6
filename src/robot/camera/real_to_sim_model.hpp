#pragma once
// The paper's real-to-sim tactile image translation (a GAN generator trained on paired real
// and simulated images), loaded as an OpenCV dnn network: ONNX (.onnx), TensorFlow (.pb),
// Caffe (.prototxt with or without .caffemodel weights), Darknet, ... Input: the preprocessed
// grey TacTip image scaled to [0, 1] as a 1x1xHxW blob; output: a 1x1xH'xW' image in [0, 1]
// (the simulated depth-image convention), returned as 8-bit.
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>
#include <string>

namespace c2f::robot::camera {

class RealToSimModel {
 public:
  /// Throws SensorError naming the file when it is missing or not a network OpenCV can read.
  /// `config_path`: the second file some formats need (.caffemodel, .pbtxt); may be empty.
  explicit RealToSimModel(const std::string& model_path, const std::string& config_path = {});

  /// Translates one CV_8UC1 image; the result is CV_8UC1. Throws SensorError if the network's
  /// output is not a single-channel image.
  cv::Mat translate(const cv::Mat& real_grey);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  cv::dnn::Net net_;
};

}  // namespace c2f::robot::camera

#include "robot/camera/real_to_sim_model.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "robot/camera/video_source.hpp"

namespace c2f::robot::camera {

RealToSimModel::RealToSimModel(const std::string& model_path, const std::string& config_path) : path_(model_path) {
  if (!std::filesystem::is_regular_file(model_path)) {
    throw SensorError(fmt::format("real-to-sim model '{}': no such file", model_path));
  }
  try {
    const std::string ext = std::filesystem::path(model_path).extension().string();
    if (ext == ".prototxt") {
      net_ = cv::dnn::readNetFromCaffe(model_path, config_path);
    } else {
      net_ = cv::dnn::readNet(model_path, config_path);
    }
  } catch (const cv::Exception& e) {
    throw SensorError(fmt::format("real-to-sim model '{}': OpenCV dnn cannot read it: {}", model_path, e.msg));
  }
  if (net_.empty()) throw SensorError(fmt::format("real-to-sim model '{}': empty network", model_path));
}

cv::Mat RealToSimModel::translate(const cv::Mat& real_grey) {
  if (real_grey.empty() || real_grey.type() != CV_8UC1) {
    throw SensorError(fmt::format("real-to-sim model '{}': input must be an 8-bit grey image", path_));
  }
  cv::Mat output;
  try {
    net_.setInput(cv::dnn::blobFromImage(real_grey, 1.0 / 255.0));
    output = net_.forward();
  } catch (const cv::Exception& e) {
    throw SensorError(fmt::format("real-to-sim model '{}' failed on a {}x{} image: {}", path_, real_grey.cols,
                                  real_grey.rows, e.msg));
  }
  if (output.dims != 4 || output.size[0] != 1 || output.size[1] != 1) {
    throw SensorError(fmt::format("real-to-sim model '{}': output is not a 1x1xHxW image", path_));
  }
  cv::Mat image(output.size[2], output.size[3], CV_32F, output.ptr<float>());
  cv::Mat out;
  image.convertTo(out, CV_8U, 255.0);  // saturating: values outside [0, 1] clip
  return out;
}

}  // namespace c2f::robot::camera

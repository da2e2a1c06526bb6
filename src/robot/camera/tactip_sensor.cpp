#include "robot/camera/tactip_sensor.hpp"

#include <fmt/format.h>

namespace c2f::robot::camera {

TactipSensor::TactipSensor(std::unique_ptr<VideoSource> source, TactipPreprocess preprocess,
                           std::unique_ptr<RealToSimModel> model, TactileCalibration calibration)
    : source_(std::move(source)), preprocess_(preprocess), model_(std::move(model)), calibration_(calibration) {}

cv::Mat TactipSensor::preprocessed() { return preprocess_tactip(source_->read(), preprocess_); }

cv::Mat TactipSensor::image() {
  if (!model_) {
    throw SensorError(fmt::format(
        "TacTip '{}': no real-to-sim model given (--tactile-model FILE): the contact-pose estimators expect the "
        "simulated depth image, and a raw TacTip image cannot stand in for it",
        source_->spec()));
  }
  return model_->translate(preprocessed());
}

}  // namespace c2f::robot::camera

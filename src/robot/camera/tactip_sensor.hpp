#pragma once
// The TacTip on the real cell: its camera, the preprocessing, and the real-to-sim model that
// turns the real image into the simulated depth-image convention the contact-pose models
// were trained on (robot/calibration.hpp, TactileCalibration).
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "robot/camera/real_to_sim_model.hpp"
#include "robot/camera/tactip_preprocess.hpp"
#include "robot/camera/video_source.hpp"
#include "robot/robot.hpp"

namespace c2f::robot::camera {

class TactipSensor {
 public:
  /// `model` may be null: then image() fails with a message saying a model is needed.
  TactipSensor(std::unique_ptr<VideoSource> source, TactipPreprocess preprocess, std::unique_ptr<RealToSimModel> model,
               TactileCalibration calibration);

  /// The simulated-convention tactile image (CV_8UC1). Throws SensorError without a model.
  cv::Mat image();
  /// The preprocessed real image (before translation), for data collection and debugging.
  cv::Mat preprocessed();
  const TactileCalibration& calibration() const { return calibration_; }

 private:
  std::unique_ptr<VideoSource> source_;
  TactipPreprocess preprocess_;
  std::unique_ptr<RealToSimModel> model_;
  TactileCalibration calibration_;
};

}  // namespace c2f::robot::camera

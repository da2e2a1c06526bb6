#pragma once
// The learned contact pose estimator: an MLP (cv::ml::ANN_MLP) on the tactile image downsampled
// plus the geometric estimate, predicting contact depth (mm) and surface angle (deg).
#include <string>

#include "perception/geometric_tactile.hpp"
#include "perception/mlp_regressor.hpp"

namespace c2f::perception {

/// Model kind in the file (models/tactile_posenet.yml).
inline constexpr const char* kTactileModelKind = "tactile_posenet";
/// The tactile image is resized (INTER_AREA) to this many pixels a side for the features.
constexpr int kTactileFeatureSide = 16;
/// 16 x 16 image + (max level, geometric depth, geometric angle).
constexpr int kTactileFeatureCount = kTactileFeatureSide * kTactileFeatureSide + 3;

/// The learned estimator's input row (1 x kTactileFeatureCount, CV_32F).
cv::Mat tactile_features(const cv::Mat& tactile, const robot::TactileCalibration& calib);

class LearnedTactileEstimator : public TactileEstimator {
 public:
  /// Loads the model; throws ModelError naming the file.
  explicit LearnedTactileEstimator(const std::string& model_path,
                                   int contact_threshold = kDefaultContactThreshold);
  explicit LearnedTactileEstimator(MlpRegressor model,
                                   int contact_threshold = kDefaultContactThreshold)
      : model_(std::move(model)), threshold_(contact_threshold) {}

  ContactPose estimate(const cv::Mat& tactile, const robot::TactileCalibration& calib) override;
  std::string name() const override { return "learned"; }

 private:
  MlpRegressor model_;
  int threshold_;
};

}  // namespace c2f::perception
